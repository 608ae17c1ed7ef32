// The bad-input corpus: mistakes a person can make with every command, by class (malformed
// numbers, NaN and infinity, values out of range, wrong YAML types, YAML syntax errors, empty and
// binary files, unknown keys and sections, missing paths, a folder where a file belongs, an output
// below a file, corrupt history records, corrupt snapshots). Each must give exit status 2, one line
// on standard error, nothing on standard output, and leave no file behind.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using shockbench::testing::run_shockbench;

struct BadInput {
  std::string
      arguments;  // {in}: the folder of prepared inputs; {out}: a folder that must not appear
};

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// A case folder holding one case file `case.yaml` with the given text (and no gates file).
void case_folder(const fs::path& dir, const std::string& text) {
  write(dir / "case.yaml", text);
}

const std::string kSod =
    "Case:\n  problem: sod\n  dims: [1]\n  end_time: 0.2\nResolution:\n  default: 100\n"
    "  ladder_1d: [100]\n  quick_1d: [100]\nInitialConditions:\n  gamma: 1.4\n  rho_left: 1\n"
    "  p_left: 1\n  rho_right: 0.125\n  p_right: 0.1\nMetrics:\n  profile: x\n";

std::string sod_with(const std::string& from, const std::string& to) {
  std::string t = kSod;
  t.replace(t.find(from), from.size(), to);
  return t;
}

// Every prepared input, made once per test process.
const fs::path& inputs() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("shockbench_bad_" + std::to_string(::getpid()));
    fs::remove_all(d);
    case_folder(d / "syntax", "Case: [1, 2\n");
    case_folder(d / "empty", "");
    case_folder(d / "binary", std::string("\x7f"
                                          "ELF\x00\x01\x02\xff\xfe",
                                          9));
    case_folder(d / "list", "- 1\n- 2\n");
    case_folder(d / "complex_key", "Case:\n  ? [end, time]\n  : 0.2\n");
    case_folder(d / "unknown_section", kSod + "Nosuch:\n  key: 1\n");
    case_folder(d / "unknown_key", sod_with("  rho_left: 1\n", "  rho_left: 1\n  rho_lft: 1\n"));
    case_folder(d / "wrong_type", sod_with("dims: [1]", "dims: one"));
    case_folder(d / "nested", sod_with("  rho_left: 1\n", "  rho_left: {a: 1}\n"));
    case_folder(d / "nan", sod_with("rho_left: 1", "rho_left: .nan"));
    case_folder(d / "inf", sod_with("p_left: 1", "p_left: .inf"));
    case_folder(d / "negative", sod_with("rho_right: 0.125", "rho_right: -0.125"));
    case_folder(d / "gamma", sod_with("gamma: 1.4", "gamma: 1.0"));
    case_folder(d / "problem", sod_with("problem: sod", "problem: blast"));
    case_folder(d / "dims", sod_with("dims: [1]", "dims: [4]"));
    case_folder(d / "end_time", sod_with("end_time: 0.2", "end_time: 0"));
    case_folder(d / "diaphragm", kSod + "  x_diaphragm: 0.7\n");
    case_folder(d / "lattice", kSod + "  lattice: hexagonal\n");
    case_folder(d / "ladder", sod_with("ladder_1d: [100]", "ladder_1d: [100, -200]"));
    case_folder(d / "bins", kSod + "  bins: 1\n");
    case_folder(d / "window", kSod + "  x_window: [0.4, -0.4]\n");
    // Sod's shock is at x = 0.526 at t = 0.3, past the window (and the wall at 0.5).
    case_folder(d / "misses",
                sod_with("end_time: 0.2", "end_time: 0.3") + "  x_window: [-0.4, 0.4]\n");
    case_folder(d / "number_text", sod_with("p_right: 0.1", "p_right: 0.1.2"));
    case_folder(d / "flag", sod_with("Metrics:\n", "  calibrate_density: perhaps\nMetrics:\n"));
    write(d / "variants_bad" / "case.yaml", kSod);
    write(d / "variants_bad" / "variants.yaml", "standard: [1\n");
    write(d / "gates" / "syntax.yaml", "- id: [\n");
    write(d / "gates" / "not_list.yaml", "id: g\n");
    write(d / "gates" / "no_bound.yaml",
          "- id: g\n  case: sod\n  dim: 1\n  resolution: 100\n  quantity: norm\n  reason: r\n");
    write(d / "gates" / "bad_quantity.yaml",
          "- id: g\n  case: sod\n  dim: 1\n  resolution: 100\n  quantity: speed\n  max: 1\n"
          "  reason: r\n");
    write(d / "gates" / "misspelt.yaml",
          "- id: g\n  case: sod\n  dim: 1\n  resolution: 100\n  quantity: norm\n  mx: 1\n"
          "  reason: r\n");
    write(d / "gates" / "wrong_type.yaml",
          "- id: g\n  case: sod\n  dim: one\n  resolution: 100\n  quantity: norm\n  max: 1\n"
          "  reason: r\n");
    write(d / "gates" / "no_reason.yaml",
          "- id: g\n  case: sod\n  dim: 1\n  resolution: 100\n  quantity: norm\n  max: 1\n");
    write(d / "gates" / "order_one_rung.yaml",
          "- id: g\n  case: sod\n  dim: 1\n  ladder: [100]\n  quantity: order\n  min: 1\n"
          "  reason: r\n");
    write(d / "gates" / "empty.yaml", "");
    write(d / "positions" / "letters.txt", "0.1\nabc\n");
    write(d / "positions" / "empty.txt", "");
    write(d / "positions" / "comments.txt", "# nothing\n\n");
    write(d / "positions" / "nan.txt", "0.1\nnan\n");
    write(d / "positions" / "inf.txt", "inf\n");
    write(d / "positions" / "two.txt", "0.1 0.2\n");
    write(d / "positions" / "binary.txt", std::string("\x00\x01\x02\x03", 4));
    write(d / "positions" / "comma.txt", "0,1\n");
    write(d / "history" / "corrupt.json", "{\"shockbench\": ");
    write(d / "history" / "empty.json", "");
    write(d / "history" / "array.json", "[1, 2]");
    write(d / "history" / "other.json", "{\"name\": \"not a record\"}");
    write(d / "history" / "overflow.json", "{\"context\": {\"load\": 21.0e6363}}");
    write(d / "a_file", "a regular file\n");
    fs::create_directories(d / "a_folder");
    fs::create_directories(d / "empty_history");
    return d;
  }();
  return dir;
}

std::string expand(std::string text, const fs::path& out) {
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"{in}", inputs().string()}, {"{out}", out.string()}}) {
    for (std::size_t p = text.find(key); p != std::string::npos; p = text.find(key, p)) {
      text.replace(p, key.size(), value);
    }
  }
  return text;
}

// The files below a folder, recursively, as relative paths.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class BadInputCorpus : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCorpus, OneLineExitTwoNothingWritten) {
  const fs::path out =
      fs::temp_directory_path() / ("shockbench_bad_out_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto before = listing(inputs());
  const std::string arguments = expand(GetParam().arguments, out);
  const auto r = run_shockbench(arguments, {}, 60);
  EXPECT_EQ(r.status, 2) << arguments << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << arguments << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << arguments << "\n" << r.out;
  EXPECT_FALSE(fs::exists(out)) << arguments << ": wrote " << out;
  EXPECT_EQ(listing(inputs()), before) << arguments << ": wrote into the input folder";
  fs::remove_all(out);
}

const std::string kRiemann =
    "reference riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -0.5 "
    "--xmax 0.5 ";
const std::string kSedov = "reference sedov --geometry spherical --gamma 1.4 --energy 1 --rho0 1 ";
const std::string kNoh = "reference noh --geometry spherical --gamma 1.6667 --t 0.6 ";

std::vector<BadInput> corpus() {
  std::vector<BadInput> c;
  auto add = [&](std::string a) { c.push_back({std::move(a)}); };
  // reference riemann: malformed numbers, NaN, infinity, ranges, triples, enumerations.
  for (const char* v :
       {"--points 0", "--points -3", "--points 2.5", "--points abc", "--points 1e99",
        "--points 10 --t 0", "--points 10 --t -1", "--points 10 --t nan", "--points 10 --t inf",
        "--points 10 --format xml", "--points 10 --bogus 1"}) {
    add(kRiemann + v + " --t 0.2");
  }
  add("reference riemann --gamma 1 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
      "--xmax 1 --points 5");
  add("reference riemann --gamma nan --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
      "--xmax 1 --points 5");
  for (const char* left :
       {"1,0", "1,0,1,2", "-1,0,1", "1,0,-1", "a,b,c", "1,,1", "1,0,inf", "nan,0,1"}) {
    add(std::string("reference riemann --gamma 1.4 --left ") + left
        + " --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 --xmax 1 --points 5");
  }
  add("reference riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin 1 "
      "--xmax -1 --points 5");
  add("reference riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin 0 "
      "--xmax 0 --points 5");
  // reference --at: missing, a folder, malformed and empty position files.
  for (const char* f : {"nosuch.txt", "a_folder", "positions/letters.txt", "positions/empty.txt",
                        "positions/comments.txt", "positions/nan.txt", "positions/inf.txt",
                        "positions/two.txt", "positions/binary.txt", "positions/comma.txt"}) {
    add("reference riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --at {in}/"
        + std::string(f));
  }
  // reference sedov, noh, oblique.
  for (const char* v :
       {"--t 1 --rmax 1 --points 4 --energy -1", "--t 1 --rmax 1 --points 4 --rho0 0",
        "--t 0 --rmax 1 --points 4", "--t 1 --rmax -1 --points 4", "--t 1 --rmax 1 --points 0",
        "--t 1 --rmax 1 --points 4 --gamma 0.9", "--t 1 --rmax 1 --points 4 --geometry conical"}) {
    add(kSedov + v);
  }
  for (const char* v : {"--rmax 1 --points 4 --u0 1", "--rmax 1 --points 4 --rho0 -1",
                        "--rmax 0 --points 4", "--rmax 1 --points 4 --t nan",
                        "--rmax 1 --points 4 --geometry flat", "--rmax 1 --points 4 --gamma 1"}) {
    add(kNoh + v);
  }
  for (const char* v :
       {"--mach 3", "--mach 0.8 --theta 5", "--mach 3 --theta 50", "--mach 3 --theta -5",
        "--mach 3 --beta 10", "--mach 3 --theta 10 --beta 30", "--mach nan --theta 10",
        "--mach 3 --theta 10 --branch middle", "--mach 3 --theta 10 --gamma 1"}) {
    add(std::string("reference oblique ") + v);
  }
  add("reference nosuch");
  // run: the command line.
  for (const char* v : {"nosuch",
                        "sod --resolution -5",
                        "sod --resolution 0",
                        "sod --resolution abc",
                        "sod --resolution nan",
                        "sod --resolution inf",
                        "sod --dim 0",
                        "sod --dim 4",
                        "sod --dim 1.5",
                        "sedov --dim 1",
                        "wedge --dim 3",
                        "sod --threads 0",
                        "sod --threads -1",
                        "sod --variant nosuch",
                        "sod --set Scheme:cfl=1.5",
                        "sod --set Scheme:cfl=nan",
                        "sod --set Scheme:cfl=abc",
                        "sod --set Scheme:cfl",
                        "sod --set =1",
                        "sod --set Scheme:=1",
                        "sod --set :cfl=1",
                        "sod --set Scheme:nokey=1",
                        "sod --set Nosuch:key=1",
                        "sod --set Scheme:kernel=gaussian",
                        "sod --set Scheme:eta=-1",
                        "sod --set InitialConditions:gamma=0.5",
                        "sod --set InitialConditions:rho_left=-1",
                        "sod --set InitialConditions:x_diaphragm=2",
                        "sod --set InitialConditions:transverse_rows=1 --dim 2",
                        "sod --dim 3 --set InitialConditions:lattice_3d=hexagonal",
                        "sod --set Metrics:bins=1",
                        "sod --set Metrics:x_window=[0.4,-0.4]",
                        "sod --set Run:skin=2",
                        "sod --set Run:memory_limit=0",
                        "sod --set Run:memory_limit=-1",
                        "sod --set Run:defer_removals=perhaps",
                        "sod --resolution 1e15",
                        "sedov --dim 3 --resolution 1e6",
                        "sod --resolution 40",
                        "sod --restart",
                        "sod --restart --no-snapshots",
                        "sedov --dim 3 --resolution 16 --set "
                        "InitialConditions:gamma=1.6666666666666667 --set Case:end_time=0.1",
                        "sod --out {in}/a_file/below",
                        "sod --cases {in}/nosuch",
                        "sod --cases {in}/a_file",
                        "sod --bogus"}) {
    add(std::string("run ") + v + " --quiet --out {out}");
  }
  // run: case files (syntax, types, values, keys) and a broken variants file.
  for (const char* d :
       {"syntax",      "empty",      "binary",       "list",        "unknown_section",
        "unknown_key", "wrong_type", "nested",       "nan",         "inf",
        "negative",    "gamma",      "problem",      "dims",        "end_time",
        "diaphragm",   "lattice",    "ladder",       "bins",        "window",
        "number_text", "flag",       "variants_bad", "complex_key", "misses"}) {
    add(std::string("run case --cases {in}/") + d + " --quiet --out {out}");
  }
  // verify and compare.
  for (const char* v : {"--suite nightly",
                        "--jobs 0",
                        "--jobs -2",
                        "--threads 0",
                        "--jobs abc",
                        "--cases nosuch",
                        "--cases sod:4",
                        "--cases sedov:1",
                        "--variants nosuch",
                        "--variants standard,,rsph",
                        "--gates {in}/nosuch.yaml",
                        "--gates {in}/gates/syntax.yaml",
                        "--gates {in}/gates/not_list.yaml",
                        "--gates {in}/gates/no_bound.yaml",
                        "--gates {in}/gates/bad_quantity.yaml",
                        "--gates {in}/gates/misspelt.yaml",
                        "--gates {in}/gates/wrong_type.yaml",
                        "--gates {in}/gates/no_reason.yaml",
                        "--gates {in}/gates/order_one_rung.yaml",
                        "--gates {in}/a_folder",
                        "--cases {in}/syntax",
                        "--cases {in}/misses",
                        "--out {in}/a_file/below",
                        "--bogus"}) {
    add(std::string("verify ") + v + " --quiet --no-report --out {out}");
  }
  for (const char* v :
       {"", "--variants standard", "--variants standard,nosuch", "--suite nightly"}) {
    add(std::string("compare ") + v + " --quiet --no-report --out {out}");
  }
  // perf: thresholds, metrics, formats, records that are not records, missing histories.
  for (const char* v :
       {"--threshold 1", "--threshold -0.1", "--threshold nan", "--alpha 0", "--alpha 1",
        "--metric wall", "--format xml", "--history {in}/nosuch", "--history {in}/empty_history",
        "{in}/history/corrupt.json {in}/history/empty.json",
        "{in}/history/overflow.json {in}/history/overflow.json",
        "{in}/history/array.json {in}/history/other.json", "{in}/nosuch.json -1",
        "{in}/a_folder -1", "99 -1"}) {
    add(std::string("perf compare ") + v);
  }
  for (const char* v : {"--repetitions 0", "--repetitions abc", "--threads 0", "--min-time -1",
                        "--bin {in}/nosuch", "--history {in}/a_file", "--suites nosuch"}) {
    add(std::string("perf record ") + v);
  }
  for (const char* v :
       {"--history {in}/nosuch --out {out}", "--targets {in}/nosuch.yaml --out {out}",
        "--targets {in}/gates/syntax.yaml --out {out}", "--out {in}/a_file/below"}) {
    add(std::string("perf dashboard ") + v);
  }
  add("perf nosuch");
  add("nosuch");
  // judge: files that are not snapshots, and its options.
  for (const char* v :
       {"{in}/a_file --case sod", "{in}/nosuch.h5 --case sod", "{in}/a_folder --case sod",
        "{in}/positions/binary.txt --case sod", "{in}/positions/two.txt --case sod",
        "{in}/positions/empty.txt --case sod", "{in}/history/corrupt.json --case sod", "--case sod",
        "{in}/a_file", "{in}/a_file --case nosuch", "{in}/a_file --case sod --format xml",
        "{in}/a_file --case sod --dim 4", "{in}/a_file --case sod --gates {in}/gates/syntax.yaml",
        "{in}/a_file --case sod --gates {in}/nosuch.yaml", "{in}/a_file --case sod --resolution -1",
        "{in}/a_file --case sod --resolution abc", "{in}/a_file --case sod --out {in}/a_file/below",
        "{in}/a_file --case sod --set Snapshot:time=-1", "{in}/a_file --case sod --bogus"}) {
    add(std::string("judge ") + v + " --out {out}");
  }
  return c;
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputCorpus, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return "Input" + std::to_string(info.index);
                         });

TEST(BadInputCorpus, HoldsAtLeastAHundredDistinctInputs) {
  auto all = corpus();
  std::vector<std::string> arguments;
  for (const auto& b : all) arguments.push_back(b.arguments);
  std::sort(arguments.begin(), arguments.end());
  EXPECT_EQ(std::adjacent_find(arguments.begin(), arguments.end()), arguments.end());
  EXPECT_GE(arguments.size(), 100u);
}

}  // namespace
