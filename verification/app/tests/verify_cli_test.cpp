// `shockbench verify` and `compare` end to end on a tiny case folder (Sod to t = 0.05 at 50 and
// 100 particles per unit length, its own gates file): the table, results.json, the exit status
// (0 all pass, 1 a gate fails, 2 bad input with nothing written), and --resume.

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using shockbench::testing::read_whole;
using shockbench::testing::run_shockbench;

class VerifyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("shockbench_verify_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cases");
    std::ofstream(dir_ / "cases" / "sod.yaml")
        << "Case:\n  problem: sod\n  dims: [1]\n  end_time: 0.05\n"
        << "Resolution:\n  default: 100\n  ladder_1d: [50, 100, 200]\n  quick_1d: [50, 100]\n"
        << "InitialConditions:\n  gamma: 1.4\n  rho_left: 1.0\n  p_left: 1.0\n  v_left: 0.0\n"
        << "  rho_right: 0.125\n  p_right: 0.1\n  v_right: 0.0\n  x_min: -0.5\n"
        << "  x_diaphragm: 0.0\n  x_max: 0.5\n"
        << "Metrics:\n  profile: x\n  bins: 50\n  x_window: [-0.4, 0.4]\n";
    write_gates(1.0e-12);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A momentum gate that holds (1e-12) and an L1 gate that holds or fails with `l1_max`.
  void write_gates(double l1_max) {
    std::ofstream(dir_ / "cases" / "gates.yaml")
        << "- id: tiny-momentum\n  case: sod\n  dim: 1\n  resolution: 100\n"
        << "  quantity: conservation\n  metric: momentum\n  max: 1.0e-12\n  reason: round-off\n"
        << "- id: tiny-l1\n  case: sod\n  dim: 1\n  resolution: 100\n  quantity: norm\n"
        << "  field: rho\n  norm: L1\n  max: " << l1_max << "\n  reason: test bound\n";
  }
  std::string args(const std::string& extra) const {
    return "--cases " + (dir_ / "cases").string() + " --out " + (dir_ / "out").string()
           + " --no-report --quiet " + extra;
  }
  fs::path dir_;
};

TEST_F(VerifyCli, AFailingGateExitsOneAndIsListedFirstWithItsValue) {
  const auto r = run_shockbench("verify " + args(""));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_LT(r.out.find("FAIL"), r.out.find("PASS")) << r.out;
  // Each row names its gate, so rows that differ only in an override can be told apart.
  EXPECT_NE(r.out.find("FAIL   tiny-l1 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS   tiny-momentum "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 2 gates passed; 2 of 2 runs finished"), std::string::npos) << r.out;
  const auto results = nlohmann::json::parse(read_whole(dir_ / "out" / "results.json"));
  EXPECT_EQ(results["suite"], "quick");
  ASSERT_EQ(results["runs"].size(), 2u);
  EXPECT_EQ(results["runs"][0]["folder"], "runs/sod-1d-standard-n50");
  // The final particle count under its one documented name.
  EXPECT_EQ(results["runs"][0]["run"]["final_particles"], results["runs"][0]["run"]["particles"]);
  EXPECT_FALSE(results["runs"][0]["run"].contains("particles_final"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "runs" / "sod-1d-standard-n100" / "errors.json"));
  ASSERT_EQ(results["gates"].size(), 2u);
  for (const auto& g : results["gates"]) {
    if (g["id"] == "tiny-l1") {
      EXPECT_EQ(g["pass"], false);
      EXPECT_GT(g["value"].get<double>(), 1.0e-12);
    } else {
      EXPECT_EQ(g["pass"], true);
    }
  }
  // Two rungs: a fit per field, weighting and profile, with its order.
  ASSERT_FALSE(results["convergence"].empty());
  EXPECT_TRUE(results["convergence"][0]["order"].is_number());
  EXPECT_EQ(results["convergence"][0]["h"].size(), 2u);
}

TEST_F(VerifyCli, AllGatesPassingExitsZeroAndResumeKeepsFinishedRuns) {
  write_gates(1.0);
  auto r = run_shockbench("verify " + args(""));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const auto stamp =
      fs::last_write_time(dir_ / "out" / "runs" / "sod-1d-standard-n50" / "run.json");
  r = run_shockbench("verify " + args("--resume"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(fs::last_write_time(dir_ / "out" / "runs" / "sod-1d-standard-n50" / "run.json"), stamp)
      << "--resume ran a finished run again";
  // A changed configuration does not match its hash: that run is made again.
  {
    std::string text = read_whole(dir_ / "cases" / "sod.yaml");
    text.replace(text.find("end_time: 0.05"), 14, "end_time: 0.04");
    std::ofstream(dir_ / "cases" / "sod.yaml") << text;
  }
  r = run_shockbench("verify " + args("--resume"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const auto run =
      nlohmann::json::parse(read_whole(dir_ / "out" / "runs" / "sod-1d-standard-n50" / "run.json"));
  EXPECT_EQ(run["t_end"].get<double>(), 0.04) << "--resume kept a run of another configuration";
}

TEST_F(VerifyCli, CompareShowsEachVariantAndTheBestPerField) {
  write_gates(1.0);
  const auto r = run_shockbench("compare " + args("--variants standard,monaghan92"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("standard"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("monaghan92"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("*"), std::string::npos) << r.out;
  const auto results = nlohmann::json::parse(read_whole(dir_ / "out" / "results.json"));
  ASSERT_EQ(results["comparison"].size(), 1u);
  EXPECT_EQ(results["comparison"][0]["variants"].size(), 2u);
  EXPECT_EQ(results["runs"].size(), 4u);
}

// The whole chain on a tiny suite: runs -> results.json -> the report (reports/, drawn by the
// build's Python), whose every image must exist and be non-empty.
TEST_F(VerifyCli, TheReportOfATinySuiteShowsOnlyImagesThatExist) {
  write_gates(1.0);
  const std::string with_report =
      "--cases " + (dir_ / "cases").string() + " --out " + (dir_ / "out").string() + " --quiet";
  const auto r = run_shockbench("verify " + with_report);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string html = read_whole(dir_ / "out" / "report" / "index.html");
  ASSERT_FALSE(html.empty());
  std::size_t images = 0;
  for (std::size_t at = html.find("src=\""); at != std::string::npos;
       at = html.find("src=\"", at + 1)) {
    const std::size_t begin = at + 5, end = html.find('"', begin);
    const fs::path image = dir_ / "out" / "report" / html.substr(begin, end - begin);
    EXPECT_TRUE(fs::exists(image) && fs::file_size(image) > 0) << image;
    ++images;
  }
  // At least profiles of both runs, the convergence plot and the conservation plot.
  EXPECT_GE(images, 4u) << html.substr(0, 2000);
  EXPECT_NE(html.find("tiny-momentum"), std::string::npos) << "the gate is not on the page";
}

TEST_F(VerifyCli, BadInputGivesOneLineExitsTwoAndWritesNothing) {
  for (const std::string bad :
       {"verify --suite medium", "verify --variants standard,nope", "verify --cases nosuch",
        "verify --cases sod:4", "compare --variants standard", "verify --gates missing.yaml",
        "verify --jobs 0", "verify --threads 0", "compare --variants standard,rsph --jobs -1"}) {
    const auto r = run_shockbench(bad + " --out " + (dir_ / "out").string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << bad << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << bad << ": wrote the suite folder";
  }
  // A bad key in a case file stops the suite before any run, naming the file and the key.
  std::ofstream(dir_ / "cases" / "sod.yaml", std::ios::app) << "  extra_key: 1\n";
  const auto r = run_shockbench("verify " + args(""));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("sod.yaml: unknown key Metrics:extra_key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
