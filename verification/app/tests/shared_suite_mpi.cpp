// `mpiexec -n K shockbench verify`: the suite's runs shared out among K ranks give the serial
// suite's results.json apart from the timings, and --resume keeps finished runs the same way
// on another rank count.

#include <algorithm>
#include <cmath>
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

// Keys that hold a measured time (they differ between any two runs of the same suite), and
// those that describe a decomposition (a decomposed run has them, a serial one does not).
bool timing_key(const std::string& key) {
  return key == "wall_s" || key == "particle_steps_per_s" || key == "started";
}
bool decomposition_key(const std::string& key) {
  return key == "ranks" || key == "decomposition";
}

// Every difference between two results.json files outside the timings, as "path: a vs b";
// numbers within `relative` of each other are equal (a decomposed run's last bits differ).
void differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                 std::vector<std::string>& out, double relative) {
  if (a.is_number() && b.is_number() && relative > 0) {
    // Below 1e-14 a value is round-off itself (a momentum balance of 1e-16), equal at any digit.
    const double x = a.get<double>(), y = b.get<double>();
    const double scale = std::max(std::abs(x), std::abs(y));
    if (scale > 1e-14 && std::abs(x - y) > relative * scale)
      out.push_back(path + ": " + a.dump() + " vs " + b.dump());
    return;
  }
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      // A gate's message prints its value, compared as a number already.
      if (timing_key(key) || (relative > 0 && (decomposition_key(key) || key == "message")))
        continue;
      if (!b.contains(key)) {
        out.push_back(path + "/" + key + ": missing");
        continue;
      }
      differences(value, b[key], path + "/" + key, out, relative);
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key) && !(relative > 0 && decomposition_key(key)))
        out.push_back(path + "/" + key + ": extra");
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      differences(a[i], b[i], path + "[" + std::to_string(i) + "]", out, relative);
    return;
  }
  if (a != b) out.push_back(path + ": " + a.dump() + " vs " + b.dump());
}

std::vector<std::string> differences(const fs::path& a, const fs::path& b, double relative = 0.0) {
  std::vector<std::string> out;
  differences(nlohmann::json::parse(read_whole(a)), nlohmann::json::parse(read_whole(b)), "", out,
              relative);
  return out;
}

int mpi_shockbench(int ranks, const std::string& args, const fs::path& err) {
  const std::string command = std::string(SHOCKBENCH_MPIEXEC)
                              + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks)
                              + " " + SHOCKBENCH_EXE + " " + args + " > /dev/null 2>"
                              + err.string();
  return WEXITSTATUS(std::system(command.c_str()));
}

TEST(SharedSuite, ResultsOnThreeRanksEqualTheSerialSuiteAndResumeOnTwo) {
  const fs::path root =
      fs::temp_directory_path() / ("shockbench_mpi_suite_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string suite = "verify --suite quick --cases sod:1 --no-report --out ";
  const auto serial = run_shockbench(suite + (root / "serial").string() + " --jobs 1 --threads 1");
  ASSERT_EQ(serial.status, 0) << serial.err;

  const fs::path shared = root / "shared";
  ASSERT_EQ(mpi_shockbench(3, suite + shared.string(), root / "err"), 0)
      << read_whole(root / "err");
  // The runs were shared: more than one rank ran some (which ones is first come, first served).
  const std::string progress = read_whole(root / "err");
  int ranks_that_ran = 0;
  for (const char* rank : {"rank 0 [", "rank 1 [", "rank 2 ["})
    ranks_that_ran += progress.find(rank) != std::string::npos ? 1 : 0;
  EXPECT_GE(ranks_that_ran, 2) << progress;
  EXPECT_EQ(differences(root / "serial" / "results.json", shared / "results.json"),
            std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(shared / "runs" / ".partial"));

  // Two runs lost; a resumed suite on two ranks makes only those again.
  const auto results = nlohmann::json::parse(read_whole(shared / "results.json"));
  const std::size_t runs = results["runs"].size();
  ASSERT_GE(runs, 4u);
  for (const int k : {0, 3})
    fs::remove_all(shared / results["runs"][k]["folder"].get<std::string>());
  ASSERT_EQ(mpi_shockbench(2, suite + shared.string() + " --resume", root / "err"), 0)
      << read_whole(root / "err");
  const std::string resumed = read_whole(root / "err");
  std::size_t kept = 0;
  for (std::size_t at = resumed.find(" kept "); at != std::string::npos;
       at = resumed.find(" kept ", at + 1))
    ++kept;
  EXPECT_EQ(kept, runs - 2) << resumed;
  EXPECT_EQ(differences(root / "serial" / "results.json", shared / "results.json"),
            std::vector<std::string>{});
  fs::remove_all(root);
}

// --ranks-per-run 2 on 4 ranks: two groups, each making its runs decomposed over its two ranks
// (and the Regularized SPH runs, which are not decomposed, on its first rank alone). Equal to
// the serial suite within 1e-9 relative: a decomposed run's norms are within 1e-12, and the
// convergence fits' standard errors and pair rates difference them, which costs digits.
TEST(SharedSuite, GroupsOfTwoRanksMakeDecomposedRunsWithTheSerialResults) {
  const fs::path root =
      fs::temp_directory_path() / ("shockbench_mpi_groups_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string suite = "verify --suite quick --cases sod:1 --no-report --out ";
  const auto serial = run_shockbench(suite + (root / "serial").string() + " --jobs 1 --threads 1");
  ASSERT_EQ(serial.status, 0) << serial.err;
  const fs::path groups = root / "groups";
  ASSERT_EQ(mpi_shockbench(4, suite + groups.string() + " --ranks-per-run 2", root / "err"), 0)
      << read_whole(root / "err");
  EXPECT_EQ(differences(root / "serial" / "results.json", groups / "results.json", 1e-9),
            std::vector<std::string>{});
  // The standard runs were decomposed over two ranks, the rsph ones made on one.
  const auto results = nlohmann::json::parse(read_whole(groups / "results.json"));
  std::size_t decomposed = 0, alone = 0;
  for (const auto& r : results["runs"]) {
    const auto run =
        nlohmann::json::parse(read_whole(groups / r["folder"].get<std::string>() / "run.json"));
    (run["variant"] == "rsph" ? alone : decomposed) += 1;
    EXPECT_EQ(run["ranks"], run["variant"] == "rsph" ? 1 : 2) << r["folder"];
  }
  EXPECT_GT(decomposed, 0u);
  EXPECT_GT(alone, 0u);
  // A group size that does not divide the ranks is bad input.
  EXPECT_EQ(mpi_shockbench(3, suite + (root / "bad").string() + " --ranks-per-run 2", root / "err"),
            2);
  EXPECT_NE(read_whole(root / "err").find("--ranks-per-run 2: must divide the 3 ranks"),
            std::string::npos)
      << read_whole(root / "err");
  fs::remove_all(root);
}

// The commands that are not shared out are refused under a launcher, with one line.
TEST(SharedSuite, CommandsThatAreNotSharedAreRefusedOnSeveralRanks) {
  const fs::path err =
      fs::temp_directory_path() / ("shockbench_mpi_refuse_" + std::to_string(::getpid()));
  for (const std::string args : {"reference riemann --gamma 1.4", "verify --update-golden"}) {
    EXPECT_EQ(mpi_shockbench(2, args, err), 2) << args;
    const std::string text = read_whole(err);
    EXPECT_NE(text.find("only run, verify and compare are spread over MPI ranks"),
              std::string::npos)
        << text;
  }
  fs::remove(err);
}

}  // namespace
