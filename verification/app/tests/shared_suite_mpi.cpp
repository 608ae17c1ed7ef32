// `mpiexec -n K shockbench verify`: the suite's runs shared out among K ranks give the serial
// suite's results.json apart from the timings, and --resume keeps finished runs the same way
// on another rank count.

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

// Keys that hold a measured time (they differ between any two runs of the same suite).
bool timing_key(const std::string& key) {
  return key == "wall_s" || key == "particle_steps_per_s" || key == "started";
}

// Every difference between two results.json files outside the timings, as "path: a vs b".
void differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                 std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (timing_key(key)) continue;
      if (!b.contains(key)) {
        out.push_back(path + "/" + key + ": missing");
        continue;
      }
      differences(value, b[key], path + "/" + key, out);
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) out.push_back(path + "/" + key + ": extra");
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      differences(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
    return;
  }
  if (a != b) out.push_back(path + ": " + a.dump() + " vs " + b.dump());
}

std::vector<std::string> differences(const fs::path& a, const fs::path& b) {
  std::vector<std::string> out;
  differences(nlohmann::json::parse(read_whole(a)), nlohmann::json::parse(read_whole(b)), "", out);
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
