// `shockbench perf` end to end, without running a real benchmark: `perf record` drives stand-in
// suites (shell scripts that answer Google Benchmark's flags with a canned JSON document), and
// `perf compare` / `perf dashboard` read small synthetic history files.

#include <regex>
#include <string>

#include "support/perf_test_records.hpp"
#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include <shockbench/perf/history.hpp>
#include <shockbench/perf/record.hpp>

namespace shockbench::testing {
namespace {

namespace fs = std::filesystem;
namespace perf = shockbench::perf;

// A stand-in bench_<name>: lists `names` for --benchmark_list_tests (filtered like
// --benchmark_filter), else copies its JSON to --benchmark_out with OMP_NUM_THREADS in it.
void fake_suite(const fs::path& bin, const std::string& name, const std::vector<std::string>& names,
                const std::vector<SyntheticBenchmark>& benchmarks) {
  auto gb = google_benchmark_json(benchmarks);
  gb["context"]["executable"] = (bin / ("bench_" + name)).string();  // as Google Benchmark writes
  for (auto& e : gb["benchmarks"]) e["omp_threads"] = "@THREADS@";
  std::string json = gb.dump();
  json = std::regex_replace(json, std::regex("\"@THREADS@\""), "@THREADS@");
  write_text(bin / (name + ".json.in"), json);
  std::string list;
  for (const auto& n : names) list += n + "\\n";
  const fs::path script = bin / ("bench_" + name);
  write_text(script,
             "#!/bin/sh\n"
             "out=''; list=0; filter=''\n"
             "for a in \"$@\"; do case \"$a\" in\n"
             "  --benchmark_out=*) out=\"${a#--benchmark_out=}\";;\n"
             "  --benchmark_list_tests*) list=1;;\n"
             "  --benchmark_filter=*) filter=\"${a#--benchmark_filter=}\";;\n"
             "esac; done\n"
             "if [ $list = 1 ]; then printf '" + list + "' | grep -E \"$filter\" || true; exit 0; fi\n"
             "echo \"stand-in suite " + name + "\"\n"
             "sed \"s/@THREADS@/$OMP_NUM_THREADS/g\" \"$(dirname \"$0\")/" + name + ".json.in\" > \"$out\"\n");
  ::chmod(script.c_str(), 0755);
}

std::string written_file(const std::string& out) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex("wrote (\\S+\\.json)"))) return {};
  return m[1];
}

TEST(PerfCli, RecordRunsEverySuiteWithTheControlAndWritesOneFile) {
  TemporaryFolder bin("perf_cli_bin"), history("perf_cli_history");
  fake_suite(bin.path, "control", {"control/triad"}, {{"control/triad", "control", {4, 5, 6}}});
  fake_suite(bin.path, "kernels", {"k/fast", "k/slow"},
             {{"k/fast", "kernels", {10, 11, 12}}, {"k/slow", "kernels", {20, 21, 22}}});
  const auto r = run_shockbench("perf record --bin " + bin.path.string() + " --history "
                                + history.path.string() + " --repetitions 3");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("stand-in suite kernels"), std::string::npos) << r.err;  // progress
  const std::string file = written_file(r.out);
  ASSERT_FALSE(file.empty()) << r.out;
  EXPECT_EQ(fs::path(file).parent_path(), history.path);
  EXPECT_TRUE(std::regex_match(fs::path(file).filename().string(),
                               std::regex("[0-9]{8}T[0-9]{6}Z-[0-9a-f_]+(-dirty)?(-[0-9]+)?\\.json|"
                                          "[0-9]{8}T[0-9]{6}Z-unknown(-dirty)?(-[0-9]+)?\\.json")))
      << file;
  const perf::PerfRecord rec = perf::read_perf_record(file);
  ASSERT_EQ(rec.benchmarks.size(), 3u);
  EXPECT_EQ(rec.benchmarks[0].name, "control/triad");  // the control runs first
  EXPECT_EQ(rec.find("k/slow")->cpu_time_ns.size(), 3u);
  EXPECT_EQ(rec.find("k/slow")->counters.at("omp_threads")[0], 1.0);  // one thread by default
  for (const char* key : {"git_commit", "compiler", "cxx_flags", "hot_flags", "cpu_model",
                          "threads", "load_average_before", "load_average_after"}) {
    EXPECT_TRUE(rec.context.contains(key)) << key;
  }
  EXPECT_NE(r.out.find("k/slow"), std::string::npos) << r.out;  // the table of medians
  // No path of the recording machine in the file: the executable is kept by name only.
  EXPECT_EQ(read_whole_file(file).find(bin.path.string()), std::string::npos);
  EXPECT_NE(read_whole_file(file).find("\"executable\": \"bench_kernels\""), std::string::npos);

  // Append-only: a second record is a second file; the first is untouched.
  const std::string before = read_whole_file(file);
  const auto r2 = run_shockbench("perf record --bin " + bin.path.string() + " --history "
                                 + history.path.string() + " --repetitions 3 --threads 2");
  ASSERT_EQ(r2.status, 0) << r2.err;
  const std::string file2 = written_file(r2.out);
  EXPECT_NE(file2, file);
  EXPECT_EQ(read_whole_file(file), before);
  EXPECT_EQ(perf::read_perf_record(file2).find("k/fast")->counters.at("omp_threads")[0], 2.0);
}

TEST(PerfCli, RecordFilterSkipsSuitesWithoutMatchButNeverTheControl) {
  TemporaryFolder bin("perf_cli_bin"), history("perf_cli_history");
  fake_suite(bin.path, "control", {"control/triad"}, {{"control/triad", "control", {4, 5, 6}}});
  fake_suite(bin.path, "kernels", {"k/fast"}, {{"k/fast", "kernels", {10, 11, 12}}});
  const auto r = run_shockbench("perf record --bin " + bin.path.string() + " --history "
                                + history.path.string() + " --filter nomatch");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("bench_kernels: no benchmark matches the filter"), std::string::npos)
      << r.err;
  const auto rec = perf::read_perf_record(written_file(r.out));
  ASSERT_EQ(rec.benchmarks.size(), 1u);
  EXPECT_EQ(rec.benchmarks[0].name, "control/triad");
}

TEST(PerfCli, RecordWithoutControlSuiteOrWithBadOptionsIsBadInput) {
  TemporaryFolder bin("perf_cli_bin"), history("perf_cli_history");
  fake_suite(bin.path, "kernels", {"k/fast"}, {{"k/fast", "kernels", {10, 11, 12}}});
  const auto r = run_shockbench("perf record --bin " + bin.path.string() + " --history "
                                + history.path.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bench_control was not found"), std::string::npos) << r.err;
  EXPECT_EQ(run_shockbench("perf record --repetitions 0 --bin " + bin.path.string()).status, 2);
  EXPECT_EQ(run_shockbench("perf record --bin /nonexistent/folder").status, 2);
  EXPECT_TRUE(fs::is_empty(history.path));
}

// Two synthetic records: k 10% slower with complete separation (p = 2/252), the rest equal.
struct TwoRecords {
  TemporaryFolder history{"perf_cli_compare"};
  fs::path base = history.path / "20261214T010000Z-aaaa.json";
  fs::path next = history.path / "20261214T020000Z-bbbb.json";
  TwoRecords() {
    const std::vector<double> s{100, 101, 102, 103, 104};
    std::vector<double> slower;
    for (double v : s) slower.push_back(1.1 * v);
    const std::vector<double> c{4, 4.1, 3.9, 4.05, 3.95};
    write_text(
        base,
        record_json("2026-12-14T01:00:00Z", "aaaa", 100,
                    {{"control/triad", "control", c}, {"k", "kernels", s}, {"same", "kernels", s}})
            .dump());
    write_text(next, record_json("2026-12-14T02:00:00Z", "bbbb", 200,
                                 {{"control/triad", "control", c},
                                  {"k", "kernels", slower},
                                  {"same", "kernels", s}})
                         .dump());
  }
};

TEST(PerfCli, CompareTheLastTwoRecordsExitsOneOnASignificantSlowdown) {
  TwoRecords t;
  const auto r = run_shockbench("perf compare --history " + t.history.path.string());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("base: " + t.base.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("new:  " + t.next.string()), std::string::npos) << r.out;
  EXPECT_TRUE(
      std::regex_search(r.out, std::regex("\\nk +102 ns +112 ns +1\\.100 +0\\.0079 +slower")))
      << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\nsame .* unchanged"))) << r.out;
  EXPECT_NE(r.out.find("summary: 1 slower, 0 faster, 1 unchanged of 2 compared"), std::string::npos)
      << r.out;

  // The other way round it is faster, and nothing is a regression.
  const auto back = run_shockbench("perf compare -1 -2 --history " + t.history.path.string());
  EXPECT_EQ(back.status, 0) << back.out << back.err;
  EXPECT_NE(back.out.find("faster"), std::string::npos) << back.out;

  // A wider noise threshold absorbs the 10%.
  EXPECT_EQ(
      run_shockbench("perf compare --threshold 0.2 --history " + t.history.path.string()).status,
      0);
}

TEST(PerfCli, CompareJsonByFilePaths) {
  TwoRecords t;
  const auto r =
      run_shockbench("perf compare " + t.base.string() + " " + t.next.string() + " --format json");
  EXPECT_EQ(r.status, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["base"]["commit"], "aaaa");
  EXPECT_EQ(j["new"]["commit"], "bbbb");
  EXPECT_EQ(j["summary"]["regression"], true);
  EXPECT_EQ(j["options"]["threshold"], 0.05);
  EXPECT_EQ(j["options"]["alpha"], 0.05);
  for (const auto& b : j["benchmarks"]) {
    if (b["name"] == "k") {
      EXPECT_EQ(b["verdict"], "slower");
      EXPECT_NEAR(b["p_value"].get<double>(), 2.0 / 252.0, 1e-12);
    }
  }
}

TEST(PerfCli, CompareReportsAndSkipsABadFileInTheHistory) {
  TwoRecords t;
  const fs::path corrupt = t.history.path / "20261214T030000Z-cccc.json";
  write_text(corrupt, "{\"shockbench_perf_record\": 1, \"recorded_at\": ");
  const auto r = run_shockbench("perf compare --history " + t.history.path.string());
  EXPECT_EQ(r.status, 1) << r.out << r.err;  // still the two good records
  EXPECT_NE(r.err.find("skipped " + corrupt.string() + ": not valid JSON"), std::string::npos)
      << r.err;
}

TEST(PerfCli, CompareBadInputIsStatusTwo) {
  TwoRecords t;
  const std::string h = " --history " + t.history.path.string();
  const auto out_of_range = run_shockbench("perf compare -5 -1" + h);
  EXPECT_EQ(out_of_range.status, 2);
  EXPECT_NE(out_of_range.err.find("BASE: index -5 is outside the history"), std::string::npos)
      << out_of_range.err;
  EXPECT_TRUE(out_of_range.out.empty());
  EXPECT_EQ(run_shockbench("perf compare --threshold 1.5" + h).status, 2);
  EXPECT_EQ(run_shockbench("perf compare --alpha 0" + h).status, 2);
  EXPECT_EQ(run_shockbench("perf compare --format xml" + h).status, 2);
  EXPECT_EQ(run_shockbench("perf compare --metric wall" + h).status, 2);
  const auto foreign = run_shockbench("perf compare " + t.base.string() + " /nonexistent.json");
  EXPECT_EQ(foreign.status, 2);
  EXPECT_NE(foreign.err.find("NEW: /nonexistent.json: cannot open"), std::string::npos)
      << foreign.err;
}

TEST(PerfCli, DashboardWritesSummaryPageAndPlots) {
  TwoRecords t;
  TemporaryFolder out("perf_cli_dashboard");
  const auto r = run_shockbench("perf dashboard --history " + t.history.path.string() + " --out "
                                + out.path.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // k is slower both raw and normalised (the control did not change).
  EXPECT_NE(r.out.find("2 record(s), 3 benchmark(s); regressions marked: 1 raw, 1 normalised"),
            std::string::npos)
      << r.out;
  const auto summary = nlohmann::json::parse(read_whole_file(out.path / "perf_summary.json"));
  ASSERT_EQ(summary["regressions"].size(), 2u);
  for (const auto& reg : summary["regressions"]) EXPECT_EQ(reg["benchmark"], "k");
  const std::string page = read_whole_file(out.path / "index.html");
  ASSERT_FALSE(page.empty());
  // Opens from disk: every image is a file beside the page, nothing is fetched from a network.
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  std::smatch m;
  std::string rest = page;
  int images = 0;
  while (std::regex_search(rest, m, std::regex("<img src='([^']+)'"))) {
    EXPECT_TRUE(fs::exists(out.path / m[1].str())) << m[1];
    ++images;
    rest = m.suffix();
  }
  EXPECT_GE(images, 2);  // the kernels family and the control
}

}  // namespace
}  // namespace shockbench::testing
