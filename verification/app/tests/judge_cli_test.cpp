// `shockbench judge` from the command line: the round trip (judge on `run`'s snapshots gives
// run's own errors.json and metrics.json bit for bit, and the convergence fit verify would make
// of them), gates deciding the exit status, the summary of a SWIFT and a Phantom snapshot, and
// bad files: one line naming the file, exit status 2, nothing written.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <shockbench/testing/files.hpp>
#include <shockbench/testing/foreign_snapshots.hpp>
#include <shockbench/testing/shock_fixtures.hpp>
#include <shockbench/verification/norms/convergence_fit.hpp>

namespace {

namespace fs = std::filesystem;
namespace st = shockbench::testing;
using shockbench::testing::run_shockbench;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// run's errors.json and judge's agree in every value but the wall time (judge ran nothing).
void expect_same_rows(nlohmann::json run_rows, nlohmann::json judge_rows) {
  ASSERT_EQ(run_rows.size(), judge_rows.size());
  for (std::size_t i = 0; i < run_rows.size(); ++i) {
    run_rows[i].erase("wall_s");
    judge_rows[i].erase("wall_s");
    EXPECT_EQ(run_rows[i], judge_rows[i]) << "row " << i;
  }
}

TEST(JudgeCli, RunSnapshotsGiveRunsOwnNumbersBitForBitAndItsConvergenceFit) {
  st::TemporaryFolder dir("judge_roundtrip");
  std::vector<std::string> snapshots;
  for (const char* n : {"50", "100", "200"}) {
    const auto r = run_shockbench(std::string("run sod --resolution ") + n
                                  + " --quiet --threads 1 --out " + dir.path.string());
    ASSERT_EQ(r.status, 0) << r.err;
    snapshots.push_back(
        (dir.path / ("sod-1d-standard-n" + std::string(n)) / "snapshot_0002.h5").string());
  }
  std::vector<nlohmann::json> run_rows;
  for (const std::string n : {"50", "100", "200"}) {
    const fs::path run = dir.path / ("sod-1d-standard-n" + n);
    const fs::path out = dir.path / ("judge-" + n);
    const auto r = run_shockbench("judge " + (run / "snapshot_0002.h5").string()
                                  + " --case sod --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    run_rows.push_back(read_json(run / "errors.json"));
    expect_same_rows(run_rows.back(), read_json(out / "errors.json"));
    EXPECT_EQ(read_json(run / "metrics.json"), read_json(out / "metrics.json")[0]["metrics"]);
    EXPECT_EQ(read_json(out / "metrics.json")[0]["format"], "shockbench");
  }
  // All three at once: the fit of each row's L1 against h_mean, as verify fits run folders.
  const fs::path out = dir.path / "judge-all";
  const auto r = run_shockbench("judge " + snapshots[0] + " " + snapshots[1] + " " + snapshots[2]
                                + " --case sod --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json results = read_json(out / "results.json");
  ASSERT_EQ(results["convergence"].size(), run_rows[0].size());
  for (std::size_t k = 0; k < run_rows[0].size(); ++k) {
    std::vector<double> h, e;
    for (const auto& rows : run_rows) {
      h.push_back(rows[k]["h_mean"].get<double>());
      e.push_back(rows[k]["L1"].get<double>());
    }
    const auto fit = shockbench::verification::fit_convergence(h, e);
    const auto& c = results["convergence"][k];
    EXPECT_EQ(c["field"], run_rows[0][k]["field"]);
    EXPECT_EQ(c["weighting"], run_rows[0][k]["weighting"]);
    EXPECT_EQ(c["order"].get<double>(), fit.order);
    EXPECT_EQ(c["resolution"], nlohmann::json({50.0, 100.0, 200.0}));
  }
  EXPECT_NE(r.out.find("convergence of L1"), std::string::npos) << r.out;
}

TEST(JudgeCli, Run2DSnapshotGivesRunsBinnedRowsBitForBit) {
  st::TemporaryFolder dir("judge_roundtrip_2d");
  const auto run = run_shockbench("run sedov --dim 2 --resolution 32 --quiet --threads 1 --out "
                                  + dir.path.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path folder = dir.path / "sedov-2d-standard-n32";
  const auto r = run_shockbench("judge " + (folder / "snapshot_0002.h5").string()
                                + " --case sedov --out " + (dir.path / "j").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_json(dir.path / "j" / "errors.json");
  EXPECT_EQ(rows.size(), 12u);
  expect_same_rows(read_json(folder / "errors.json"), rows);
  EXPECT_EQ(read_json(folder / "metrics.json"),
            read_json(dir.path / "j" / "metrics.json")[0]["metrics"]);
}

TEST(JudgeCli, GatesDecideTheExitStatus) {
  st::TemporaryFolder dir("judge_gates");
  const double delta = 1e-3;
  const fs::path file = dir.path / "sod_0002.hdf5";
  st::write_swift_layout(file, st::sod_particles(0.2, delta));
  auto gates = [&](const std::string& name, const std::string& text) {
    st::write_text(dir.path / name, text);
    return (dir.path / name).string();
  };
  const std::string norm =
      "- id: mycode-sod-density\n  case: sod\n  dim: 1\n  resolution: 225\n  quantity: norm\n"
      "  field: rho\n  norm: L1\n  max: BOUND\n  reason: \"the offset\"\n"
      "- id: other-case\n  case: sedov\n  dim: 3\n  resolution: 1\n  quantity: norm\n"
      "  max: 1\n  reason: \"ignored\"\n";
  auto with_bound = [&](const char* bound) {
    std::string t = norm;
    t.replace(t.find("BOUND"), 5, bound);
    return t;
  };
  auto pass = run_shockbench("judge " + file.string() + " --case sod --gates "
                             + gates("pass.yaml", with_bound("1.1e-3")) + " --out "
                             + (dir.path / "a").string());
  EXPECT_EQ(pass.status, 0) << pass.out << pass.err;
  EXPECT_NE(pass.out.find("PASS   mycode-sod-density"), std::string::npos) << pass.out;
  auto fail = run_shockbench("judge " + file.string() + " --case sod --gates "
                             + gates("fail.yaml", with_bound("0.9e-3")) + " --out "
                             + (dir.path / "b").string());
  EXPECT_EQ(fail.status, 1) << fail.out << fail.err;
  EXPECT_NE(fail.out.find("FAIL   mycode-sod-density"), std::string::npos) << fail.out;
  EXPECT_FALSE(read_json(dir.path / "b" / "results.json")["gates"][0]["pass"].get<bool>());
  // A gate at a resolution no snapshot has is not judged, and fails.
  auto missing = run_shockbench("judge " + file.string() + " --case sod --resolution 400 --gates "
                                + gates("p2.yaml", with_bound("1.1e-3")) + " --out "
                                + (dir.path / "c").string());
  EXPECT_EQ(missing.status, 1) << missing.out;
  EXPECT_NE(missing.out.find("no snapshot has resolution 225"), std::string::npos) << missing.out;
  // A file with no gate for the case is bad input.
  const std::string other = norm.substr(norm.find("- id: other-case"));
  auto none = run_shockbench("judge " + file.string() + " --case sod --gates "
                             + gates("p3.yaml", other) + " --out " + (dir.path / "d").string());
  EXPECT_EQ(none.status, 2) << none.out;
  EXPECT_NE(none.err.find("no gate names case sod in 1D"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir.path / "d"));
}

TEST(JudgeCli, PrintsWhatItReadAndTheNorms) {
  st::TemporaryFolder dir("judge_summary");
  const fs::path swift = dir.path / "sod_0002.hdf5";
  st::write_swift_layout(swift, st::sod_particles(0.2, 1e-3));
  const auto r =
      run_shockbench("judge " + swift.string() + " --case sod --out " + (dir.path / "a").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("swift, 225 particles, t = 0.2, gamma = 1.4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  rho   particle  particles   1.0000e-03"), std::string::npos) << r.out;
  const fs::path phantom = dir.path / "blast_00010.h5";
  st::PhantomOptions o;
  o.time = 0.08;
  o.massoftype_gas = 1.0 / 4096;
  o.udist = 3.086e18;
  st::write_phantom_layout(phantom, st::sedov_phantom_particles(0.08, 1e-2, 16, 1.2), o);
  const auto p = run_shockbench("judge " + phantom.string() + " --case sedov --out "
                                + (dir.path / "b").string());
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_NE(p.out.find("phantom, 4096 particles, t = 0.08"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("note: density derived from the smoothing length: rho = m (1.2 / h)^3"),
            std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("units: code units of the file assumed (udist = 3.086e+18"),
            std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("  p     bin       binned-r    2.0000e-02"), std::string::npos) << p.out;
}

TEST(JudgeCli, ReportDrawsTheJudgedSnapshotsAgainstTheExactSolution) {
  st::TemporaryFolder dir("judge_report");
  const fs::path file = dir.path / "sod_0002.hdf5";
  st::write_swift_layout(file, st::sod_particles(0.2, 1e-3));
  const fs::path out = dir.path / "out";
  const auto r =
      run_shockbench("judge " + file.string() + " --case sod --report --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string page = st::read_whole_file(out / "report" / "index.html");
  EXPECT_NE(page.find("img/sod-1d-swift-n225-profiles.png"), std::string::npos);
  EXPECT_NE(page.find(", 0 not drawn"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "report" / "img" / "sod-1d-swift-n225-profiles.png"));
  // The report's snapshot is ShockBench's layout: judged again, it gives the same rows.
  const fs::path again = dir.path / "again";
  const auto j =
      run_shockbench("judge " + (out / "runs" / "sod-1d-swift-n225" / "snapshot_0000.h5").string()
                     + " --case sod --out " + again.string());
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(read_json(out / "errors.json"), read_json(again / "errors.json"));
}

struct BadFile {
  std::string name, arguments, expect;
};

TEST(JudgeCli, BadFilesGiveOneLineExitTwoAndWriteNothing) {
  st::TemporaryFolder dir("judge_bad_cli");
  const st::ForeignParticles p = st::sod_particles(0.2, 0.0, 80);
  st::SwiftOptions o;
  o.leave_out = "SmoothingLengths";
  st::write_swift_layout(dir.path / "no_h.hdf5", p, o);
  o = {};
  o.coordinates_two_columns = true;
  st::write_swift_layout(dir.path / "shape.hdf5", p, o);
  st::ForeignParticles nan = p;
  nan.p[3] = std::nan("");
  st::write_swift_layout(dir.path / "nan.hdf5", nan);
  o = {};
  o.gamma = 5.0f / 3.0f;
  st::write_swift_layout(dir.path / "gamma.hdf5", p, o);
  st::write_swift_layout(dir.path / "good.hdf5", p);
  fs::copy_file(dir.path / "good.hdf5", dir.path / "truncated.hdf5");
  fs::resize_file(dir.path / "truncated.hdf5", fs::file_size(dir.path / "good.hdf5") / 3);
  st::write_text(dir.path / "binary.dat", std::string("\x7f"
                                                      "ELF\x02\x01\x00\x00",
                                                      8));
  st::PhantomOptions po;
  po.leave_out = "u";
  st::write_phantom_layout(dir.path / "isothermal.h5", st::sedov_phantom_particles(0.08, 0, 4, 1.2),
                           po);
  const std::vector<BadFile> bad = {
      {"missing dataset", "no_h.hdf5 --case sod",
       "/PartType0/SmoothingLengths (or SmoothingLength) is missing"},
      {"wrong shape", "shape.hdf5 --case sod", "expected N x 3"},
      {"NaN", "nan.hdf5 --case sod", "the pressure of particle 3 is nan"},
      {"truncated", "truncated.hdf5 --case sod", "truncated or corrupt HDF5 file"},
      {"unknown layout", "binary.dat --case sod", "unknown layout"},
      {"gamma", "gamma.hdf5 --case sod", "differs from case sod's InitialConditions:gamma = 1.4"},
      {"dimension", "good.hdf5 --case noh", "a 1D snapshot, but --case noh runs in 2, 3"},
      {"phantom 3D only", "isothermal.h5 --case sod --dim 1", "Phantom dumps are 3D"},
      {"isothermal", "isothermal.h5 --case sedov", "/particles/u is missing"},
      {"dim", "good.hdf5 --case sod --dim 2", "a 1D snapshot, not --dim 2"},
      {"resolution count", "good.hdf5 --case sod --resolution 1,2", "2 labels for 1 snapshots"},
  };
  const fs::path out = dir.path / "out";
  for (const auto& b : bad) {
    std::string args = b.arguments;
    args.insert(0, (dir.path / "").string());
    const auto r = run_shockbench("judge " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << b.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << b.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << b.name << ": " << r.out;
    EXPECT_FALSE(fs::exists(out)) << b.name << ": wrote " << out;
  }
}

}  // namespace
