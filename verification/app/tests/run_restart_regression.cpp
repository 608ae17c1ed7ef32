// `shockbench run --restart`: a run killed with SIGKILL part way and restarted with the same
// command line finishes with every output equal to the uninterrupted run's, bit for bit (one
// thread), timings apart. The uninterrupted run is the oracle; the cases cover the standard
// scheme, Regularized SPH with levels (the regularizer's state) and an open flow past a body
// (inflow buffer, departed particles, deferred removals).

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <shockbench/solver/io/snapshot.hpp>

namespace {

namespace fs = std::filesystem;
using shockbench::testing::read_whole;
using shockbench::testing::run_shockbench;

struct RestartCase {
  std::string name;
  std::string arguments;  // the run's command line after `run`, without --out
  std::string folder;     // the run folder's name
  int kill_after = 0;     // SIGKILL once snapshot_<kill_after> exists
  int last = 0;           // the final snapshot's index
  int threads = 1;
};

void PrintTo(const RestartCase& c, std::ostream* os) {
  *os << c.name;
}

std::vector<RestartCase> restart_cases() {
  return {
      {"sod_2d_standard", "sod --dim 2 --resolution 60 --set Case:snapshots=10",
       "sod-2d-standard-n60", 3, 10},
      {"sod_2d_rsph_levels",
       "sod --dim 2 --resolution 60 --variant rsph-levels --set Case:snapshots=10",
       "sod-2d-rsph-levels-n60", 3, 10},
      {"windtunnel_step",
       "windtunnel-step --resolution 20 --set Case:snapshots=8 --set Case:end_time=1.6",
       "windtunnel-step-2d-standard-n20", 3, 8},
      {"sod_2d_two_threads", "sod --dim 2 --resolution 60 --set Case:snapshots=10",
       "sod-2d-standard-n60", 3, 10, 2},
      {"sedov_2d_individual_steps",
       "sedov --dim 2 --resolution 64 --set Case:snapshots=10 --set Run:timesteps=individual",
       "sedov-2d-standard-n64", 3, 10},
  };
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Starts the program with the words as arguments, stdout and stderr to /dev/null.
pid_t start_program(const std::vector<std::string>& words) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(SHOCKBENCH_EXE));
    for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(SHOCKBENCH_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

std::string snapshot_name(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "snapshot_%04d.h5", index);
  return buffer;
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Every particle field, the departed sets and the run state of two snapshots, bit for bit.
std::string snapshot_difference(const fs::path& a_path, const fs::path& b_path) {
  using namespace shockbench::solver;
  const Snapshot<2> a = read_snapshot<2>(a_path), b = read_snapshot<2>(b_path);
  auto fields = [](const ParticleSet<2>& p, const ParticleSet<2>& q) -> std::string {
    if (!same_bits(p.x, q.x)) return "x";
    if (!same_bits(p.v, q.v)) return "v";
    if (!same_bits(p.a, q.a)) return "a";
    if (!same_bits(p.m, q.m)) return "m";
    if (!same_bits(p.rho, q.rho)) return "rho";
    if (!same_bits(p.u, q.u)) return "u";
    if (!same_bits(p.dudt, q.dudt)) return "dudt";
    if (!same_bits(p.p, q.p)) return "p";
    if (!same_bits(p.cs, q.cs)) return "cs";
    if (!same_bits(p.h, q.h)) return "h";
    if (!same_bits(p.omega, q.omega)) return "omega";
    if (!same_bits(p.alpha, q.alpha)) return "alpha";
    if (!same_bits(p.dalpha_dt, q.dalpha_dt)) return "dalpha_dt";
    if (!same_bits(p.div_v, q.div_v)) return "div_v";
    if (!same_bits(p.curl_v, q.curl_v)) return "curl_v";
    if (!same_bits(p.ddiv_v_dt, q.ddiv_v_dt)) return "ddiv_v_dt";
    if (!same_bits(p.id, q.id)) return "id";
    if (!same_bits(p.level, q.level)) return "level";
    return "";
  };
  if (const std::string f = fields(a.particles, b.particles); !f.empty()) return "field " + f;
  if (a.departed.size() != b.departed.size()) return "departed set count";
  for (std::size_t k = 0; k < a.departed.size(); ++k) {
    if (const std::string f = fields(a.departed[k], b.departed[k]); !f.empty())
      return "departed " + f;
  }
  if (a.metadata.run_state != b.metadata.run_state || a.metadata.step != b.metadata.step
      || a.metadata.time != b.metadata.time || a.metadata.dt != b.metadata.dt)
    return "run state";
  if (a.metadata.extra_groups.size() != b.metadata.extra_groups.size()) return "extra groups";
  for (std::size_t g = 0; g < a.metadata.extra_groups.size(); ++g) {
    const auto &ga = a.metadata.extra_groups[g], &gb = b.metadata.extra_groups[g];
    if (ga.name != gb.name || ga.attributes != gb.attributes) return "group " + ga.name;
    if (ga.arrays.size() != gb.arrays.size()) return "arrays of " + ga.name;
    for (std::size_t k = 0; k < ga.arrays.size(); ++k) {
      if (!same_bits(ga.arrays[k].second, gb.arrays[k].second))
        return "array " + ga.name + "/" + ga.arrays[k].first;
    }
  }
  return "";
}

// The keys that measure the machine, not the run.
const std::set<std::string> timing_keys = {"wall_s", "particle_steps_per_s", "restarted_from"};

nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object()) {
    for (const auto& k : timing_keys) j.erase(k);
    for (auto& [k, v] : j.items()) v = without_timings(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_timings(v);
  }
  return j;
}

// errors.csv without its wall_s column.
std::string without_wall_column(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  const auto wall = std::find(header.begin(), header.end(), "wall_s");
  EXPECT_EQ(wall, header.end() - 1) << "errors.csv: wall_s is expected to be the last column";
  out += line.substr(0, line.rfind(',')) + "\n";
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// Every file of the uninterrupted run's folder against the restarted one's: "" when all agree.
std::vector<std::string> compare_folders(const fs::path& a, const fs::path& b, int* compared) {
  std::vector<std::string> differences;
  for (const auto& entry : fs::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    const fs::path other = b / name;
    ++*compared;
    if (!fs::exists(other)) {
      differences.push_back(name + " is missing");
      continue;
    }
    std::string why;
    if (entry.path().extension() == ".h5") {
      why = snapshot_difference(entry.path(), other);
    } else if (name == "run.json" || name == "errors.json") {
      if (without_timings(nlohmann::json::parse(read_whole(entry.path())))
          != without_timings(nlohmann::json::parse(read_whole(other))))
        why = "differs apart from timings";
    } else if (name == "errors.csv") {
      if (without_wall_column(read_whole(entry.path())) != without_wall_column(read_whole(other)))
        why = "differs apart from wall_s";
    } else if (read_whole(entry.path()) != read_whole(other)) {
      why = "differs";
    }
    if (!why.empty()) differences.push_back(name + ": " + why);
  }
  return differences;
}

class RunRestart : public ::testing::TestWithParam<RestartCase> {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("shockbench_restart_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_P(RunRestart, AKilledRunRestartedEqualsTheUninterruptedRunBitForBit) {
  const RestartCase& c = GetParam();
  const std::string common =
      "run " + c.arguments + " --threads " + std::to_string(c.threads) + " --quiet --out ";
  const auto straight = run_shockbench(common + (root_ / "straight").string());
  ASSERT_EQ(straight.status, 0) << straight.err;

  // Killed once snapshot kill_after exists: the run has gone past it, not to its end.
  const fs::path killed = root_ / "killed";
  const fs::path folder = killed / c.folder;
  std::vector<std::string> words = split_words(common + killed.string());
  const pid_t pid = start_program(words);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(folder / snapshot_name(c.kill_after))
         && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the run ended before the kill landed";
  ASSERT_FALSE(fs::exists(folder / "run.json")) << "the kill came after the run's end";
  ASSERT_FALSE(fs::exists(folder / snapshot_name(c.last)));
  int written = 0;
  while (fs::exists(folder / snapshot_name(written + 1))) ++written;
  std::printf("[restart] %s: killed after snapshot %d of %d\n", c.name.c_str(), written, c.last);

  // A torn snapshot beyond the last complete one (as a writer without atomic renames would leave)
  // is passed over.
  {
    const std::string whole = read_whole(folder / snapshot_name(written));
    std::ofstream torn(folder / snapshot_name(written + 1), std::ios::binary);
    torn << whole.substr(0, whole.size() / 2);
  }
  const auto restarted = run_shockbench(common + killed.string() + " --restart");
  ASSERT_EQ(restarted.status, 0) << restarted.err;
  EXPECT_NE(restarted.err.find("passes over " + snapshot_name(written + 1)), std::string::npos)
      << restarted.err;
  const auto run = nlohmann::json::parse(read_whole(folder / "run.json"));
  EXPECT_EQ(run["restarted_from"]["snapshot"], snapshot_name(written));

  int compared = 0;
  const auto differences = compare_folders(root_ / "straight" / c.folder, folder, &compared);
  std::printf("[restart] %s: %d files compared, %zu differ\n", c.name.c_str(), compared,
              differences.size());
  EXPECT_GE(compared, 2 * (c.last + 1) + 6);  // snapshots and their .xmf, logs, errors, run
  for (const auto& d : differences) ADD_FAILURE() << c.name << ": " << d;
}

INSTANTIATE_TEST_SUITE_P(Cases, RunRestart, ::testing::ValuesIn(restart_cases()),
                         [](const auto& info) { return info.param.name; });

// A restart needs the same configuration and a snapshot to start from: otherwise one line on
// stderr, exit 2, and the folder as it was.
TEST(RunRestartInput, ARestartThatCannotContinueIsRefusedWithOneLine) {
  const fs::path root =
      fs::temp_directory_path() / ("shockbench_restart_in_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string run =
      "run sod --dim 1 --resolution 50 --set Case:snapshots=3 --quiet --out " + root.string();
  auto r = run_shockbench(run + " --restart");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nothing to restart"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root));

  ASSERT_EQ(run_shockbench(run).status, 0);
  const fs::path folder = root / "sod-1d-standard-n50";
  const std::string before = read_whole(folder / "run.json");
  r = run_shockbench(run + " --set Scheme:cfl=0.2 --restart");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("was written by configuration"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(read_whole(folder / "run.json"), before);

  r = run_shockbench(run + " --no-snapshots --restart");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--no-snapshots"), std::string::npos) << r.err;

  for (int k = 0; k < 3; ++k) fs::remove(folder / snapshot_name(k));
  r = run_shockbench(run + " --restart");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no complete snapshot"), std::string::npos) << r.err;
  fs::remove_all(root);
}

}  // namespace
