// `mpiexec -n K shockbench run`: the run decomposed over K ranks gives the serial run's answer:
// the same step count and final particle count, and conserved totals, error norms and metrics
// equal to it within 1e-12 relative (the pair sums run in another order on each rank's set, so
// the last bits differ; docs/architecture.md, "MPI").

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using shockbench::testing::read_whole;
using shockbench::testing::run_shockbench;

struct RunFiles {
  nlohmann::json run, errors, metrics;
};

RunFiles read_run(const fs::path& folder) {
  return {nlohmann::json::parse(read_whole(folder / "run.json")),
          nlohmann::json::parse(read_whole(folder / "errors.json")),
          nlohmann::json::parse(read_whole(folder / "metrics.json"))};
}

bool close(double a, double b, double rel) {
  return a == b || std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

struct DecomposedCase {
  std::string name, arguments, folder;
};

void PrintTo(const DecomposedCase& c, std::ostream* os) {
  *os << c.name;
}

class DecomposedRun : public ::testing::TestWithParam<DecomposedCase> {};

TEST_P(DecomposedRun, EqualsTheSerialRunOnOneToFourRanks) {
  const DecomposedCase& c = GetParam();
  const fs::path root =
      fs::temp_directory_path() / ("shockbench_mpi_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string args = "run " + c.arguments + " --threads 1 --quiet --no-snapshots --out ";
  const auto serial = run_shockbench(args + (root / "serial").string());
  ASSERT_EQ(serial.status, 0) << serial.err;
  const RunFiles s = read_run(root / "serial" / c.folder);
  for (int ranks = 1; ranks <= 4; ++ranks) {
    const fs::path out = root / ("ranks" + std::to_string(ranks));
    const std::string command = std::string(SHOCKBENCH_MPIEXEC)
                                + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks)
                                + " " + SHOCKBENCH_EXE + " " + args + out.string()
                                + " > /dev/null 2>" + (root / "err").string();
    ASSERT_EQ(std::system(command.c_str()), 0) << read_whole(root / "err");
    const RunFiles p = read_run(out / c.folder);
    SCOPED_TRACE(c.name + " on " + std::to_string(ranks) + " ranks");
    EXPECT_EQ(p.run["ranks"], ranks);
    EXPECT_EQ(p.run["steps"], s.run["steps"]);
    EXPECT_EQ(p.run["final_particles"], s.run["final_particles"]);
    EXPECT_TRUE(close(p.run["mean_neighbours"], s.run["mean_neighbours"], 1e-12));
    if (ranks > 1) {
      double owned = 0.0;
      for (const auto& n : p.run["decomposition"]["particles"]) owned += n.get<double>();
      EXPECT_EQ(owned, s.run["final_particles"].get<double>());
      EXPECT_EQ(p.run["decomposition"]["particles"].size(), std::size_t(ranks));
    }
    for (const char* when : {"initial", "final"}) {
      const auto& a = p.run["conservation"][when];
      const auto& b = s.run["conservation"][when];
      for (const char* key : {"mass", "kinetic", "thermal", "total"})
        EXPECT_TRUE(close(a[key], b[key], 1e-12))
            << when << " " << key << ": " << a[key] << " vs " << b[key];
    }
    ASSERT_EQ(p.errors.size(), s.errors.size());
    for (std::size_t r = 0; r < s.errors.size(); ++r) {
      for (const char* norm : {"L1", "L2", "Linf"}) {
        EXPECT_TRUE(close(p.errors[r][norm], s.errors[r][norm], 1e-12))
            << s.errors[r]["field"] << " " << s.errors[r]["weighting"] << " "
            << s.errors[r]["profile"] << " " << norm << ": " << p.errors[r][norm] << " vs "
            << s.errors[r][norm];
      }
    }
    for (const auto& [key, value] : s.metrics.items()) {
      if (!value.is_number()) continue;
      EXPECT_TRUE(close(p.metrics[key], value, 1e-10))
          << key << ": " << p.metrics[key] << " vs " << value;
    }
  }
  fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DecomposedRun,
    ::testing::Values(
        DecomposedCase{"sod_1d_walls", "sod --dim 1 --resolution 200", "sod-1d-standard-n200"},
        DecomposedCase{"sod_2d", "sod --dim 2 --resolution 40", "sod-2d-standard-n40"},
        DecomposedCase{"sedov_2d", "sedov --dim 2 --resolution 24", "sedov-2d-standard-n24"},
        DecomposedCase{"noh_2d", "noh --dim 2 --resolution 20", "noh-2d-standard-n20"},
        DecomposedCase{"sedov_3d", "sedov --dim 3 --resolution 10", "sedov-3d-standard-n10"}),
    [](const auto& info) { return info.param.name; });

// A run written on 2 ranks, cut back to an early snapshot and restarted on 4, ends as the serial
// uninterrupted run does (to the tolerance of a decomposed run).
TEST(DecomposedRestart, ASnapshotOfTwoRanksRestartsOnFourAsTheSerialRunEnds) {
  const fs::path root =
      fs::temp_directory_path() / ("shockbench_mpi_rs_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string args =
      "run sod --dim 2 --resolution 40 --set Case:snapshots=6 --threads 1 --quiet --out ";
  ASSERT_EQ(run_shockbench(args + (root / "serial").string()).status, 0);
  auto mpi = [&](int ranks, const std::string& extra) {
    const std::string command = std::string(SHOCKBENCH_MPIEXEC)
                                + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks)
                                + " " + SHOCKBENCH_EXE + " " + args + (root / "mpi").string()
                                + extra + " > /dev/null 2>" + (root / "err").string();
    return std::system(command.c_str());
  };
  ASSERT_EQ(mpi(2, ""), 0) << read_whole(root / "err");
  const fs::path folder = root / "mpi" / "sod-2d-standard-n40";
  for (int k = 3; k <= 6; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshot_%04d", k);
    fs::remove(folder / (std::string(name) + ".h5"));
    fs::remove(folder / (std::string(name) + ".xmf"));
  }
  fs::remove(folder / "run.json");
  ASSERT_EQ(mpi(4, " --restart"), 0) << read_whole(root / "err");
  const RunFiles s = read_run(root / "serial" / "sod-2d-standard-n40");
  const RunFiles p = read_run(folder);
  EXPECT_EQ(p.run["restarted_from"]["snapshot"], "snapshot_0002.h5");
  EXPECT_EQ(p.run["ranks"], 4);
  EXPECT_EQ(p.run["steps"], s.run["steps"]);
  for (const char* key : {"mass", "kinetic", "thermal", "total"})
    EXPECT_TRUE(
        close(p.run["conservation"]["final"][key], s.run["conservation"]["final"][key], 1e-12))
        << key;
  ASSERT_EQ(p.errors.size(), s.errors.size());
  for (std::size_t r = 0; r < s.errors.size(); ++r)
    for (const char* norm : {"L1", "L2", "Linf"})
      EXPECT_TRUE(close(p.errors[r][norm], s.errors[r][norm], 1e-12))
          << s.errors[r]["field"] << " " << norm;
  fs::remove_all(root);
}

// What is not decomposed yet is refused on several ranks with one line, exit 2.
TEST(DecomposedRunInput, OpenFlowsAndRegularizedSphAreRefusedOnSeveralRanks) {
  const fs::path root =
      fs::temp_directory_path() / ("shockbench_mpi_no_" + std::to_string(::getpid()));
  for (const std::string args :
       {"sod --dim 2 --resolution 30 --variant rsph", "wedge --resolution 20"}) {
    const std::string command = std::string(SHOCKBENCH_MPIEXEC)
                                + " --allow-run-as-root --oversubscribe -n 2 " + SHOCKBENCH_EXE
                                + " run " + args + " --quiet --out " + (root / "out").string()
                                + " > /dev/null 2>" + (root.string() + ".err");
    const int raw = std::system(command.c_str());
    EXPECT_EQ(WEXITSTATUS(raw), 2) << args;
    const std::string err = read_whole(root.string() + ".err");
    EXPECT_NE(err.find("not decomposed over MPI ranks yet"), std::string::npos) << err;
    // One line from the program (mpiexec adds its own report of the exit status).
    std::size_t ours = 0;
    for (std::size_t at = err.find("shockbench"); at != std::string::npos;
         at = err.find("shockbench", at + 1))
      ++ours;
    EXPECT_EQ(ours, 1u) << err;
    EXPECT_FALSE(fs::exists(root / "out"));
  }
  fs::remove(root.string() + ".err");
}

}  // namespace
