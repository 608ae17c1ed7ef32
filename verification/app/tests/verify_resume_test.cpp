// `shockbench verify` killed part way, then `verify --resume`: killing the program leaves no
// process behind and no half-written results.json, killing one run's process fails that run only,
// and after --resume the finished runs are the files they were while the rest are made again,
// with a results.json equal to the uninterrupted suite's apart from its timings.

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "support/run_program.hpp"
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <shockbench/testing/files.hpp>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using shockbench::testing::read_whole;
using shockbench::testing::TemporaryFolder;
using shockbench::testing::write_text;
using Clock = std::chrono::steady_clock;

// The keys that hold a clock reading or a duration: results.json's `started` and `wall_s`, and
// each run's `wall_s` and `particle_steps_per_s` (its run.json as results.json embeds it).
const std::set<std::string> kTimingKeys = {"started", "wall_s", "particle_steps_per_s"};

nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object()) {
    for (const auto& key : kTimingKeys) j.erase(key);
    for (auto& [key, value] : j.items()) value = without_timings(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_timings(value);
  }
  return j;
}

// Each gate's id with its verdict and value.
std::map<std::string, std::pair<bool, nlohmann::json>> verdicts(const nlohmann::json& results) {
  std::map<std::string, std::pair<bool, nlohmann::json>> out;
  for (const auto& g : results["gates"]) out[g["id"]] = {g["pass"].get<bool>(), g["value"]};
  return out;
}

// A process as /proc/<pid>/stat shows it.
struct Process {
  pid_t pid = 0, parent = 0, group = 0;
  char state = '?';
};

std::vector<Process> processes() {
  std::vector<Process> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    const std::string stat = read_whole(e.path() / "stat");
    const std::size_t close = stat.rfind(')');  // the command name may hold spaces and ')'
    if (close == std::string::npos) continue;
    Process p;
    p.pid = std::stoi(name);
    if (std::sscanf(stat.c_str() + close + 1, " %c %d %d", &p.state, &p.parent, &p.group) == 3) {
      out.push_back(p);
    }
  }
  return out;
}

// The processes of a group that still run (a zombie has ended, it only waits to be reaped).
std::vector<pid_t> alive_in_group(pid_t group) {
  std::vector<pid_t> out;
  for (const auto& p : processes()) {
    if (p.group == group && p.state != 'Z') out.push_back(p.pid);
  }
  return out;
}

// The command line of a process, its arguments joined by spaces.
std::string command_line(pid_t pid) {
  std::string text = read_whole(fs::path("/proc") / std::to_string(pid) / "cmdline");
  std::replace(text.begin(), text.end(), '\0', ' ');
  return text;
}

// Every file and folder below a folder with its size and modification time, to see whether
// anything still writes there.
using Listing = std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>>;

Listing listing(const fs::path& dir) {
  Listing out;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    const auto size = e.is_regular_file() ? e.file_size() : 0;
    out[fs::relative(e.path(), dir).string()] = {size, e.last_write_time()};
  }
  return out;
}

// The paths that appeared, went or changed between two listings, one a line.
std::string changes(const Listing& before, const Listing& after) {
  std::string out;
  for (const auto& [name, entry] : after) {
    const auto was = before.find(name);
    if (was == before.end()) {
      out += "  new:     " + name + "\n";
    } else if (was->second != entry) {
      out += "  changed: " + name + "\n";
    }
  }
  for (const auto& [name, entry] : before) {
    if (!after.count(name)) out += "  gone:    " + name + "\n";
  }
  return out;
}

// A suite run by `verify` in a process group of its own, so that the test can kill it and see
// what it leaves behind.
class Suite {
 public:
  explicit Suite(const std::vector<std::string>& arguments, const fs::path& log) {
    std::vector<std::string> argv = {SHOCKBENCH_EXE};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::vector<char*> pointers;
    for (auto& a : argv) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    const int error =
        posix_spawn(&pid_, pointers[0], &files, &attributes, pointers.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    if (error != 0) pid_ = 0;
  }
  Suite(const Suite&) = delete;
  Suite& operator=(const Suite&) = delete;
  // Whatever a failed test left running of this suite is killed; a group with members left
  // cannot have had its id reused, so nothing but the suite's own processes is hit.
  ~Suite() {
    if (pid_ <= 0) return;
    if (!reaped_) {
      ::kill(-pid_, SIGKILL);
      wait();
    } else if (!alive_in_group(pid_).empty()) {
      ::kill(-pid_, SIGKILL);
    }
  }
  pid_t pid() const { return pid_; }
  // The exit status, or 128 + the signal that killed it.
  int wait() {
    int raw = 0;
    if (::waitpid(pid_, &raw, 0) != pid_) return -1;
    reaped_ = true;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  }
  // True once the program has ended (and been reaped).
  bool ended() {
    int raw = 0;
    if (!reaped_ && ::waitpid(pid_, &raw, WNOHANG) == pid_) reaped_ = true;
    return reaped_;
  }
  // The `shockbench run` processes the suite has started and that still run.
  std::vector<pid_t> runs() const {
    std::vector<pid_t> out;
    for (const auto& p : processes()) {
      if (p.parent == pid_ && p.state != 'Z'
          && command_line(p.pid).find(" run ") != std::string::npos) {
        out.push_back(p.pid);
      }
    }
    return out;
  }

 private:
  pid_t pid_ = 0;
  bool reaped_ = false;
};

class VerifyResume : public ::testing::Test {
 protected:
  static constexpr std::size_t kRuns = 3;

  void SetUp() override {
    write_text(dir_.path / "cases" / "sod.yaml",
               "Case:\n  problem: sod\n  dims: [1]\n  end_time: 0.2\n"
               "Resolution:\n  default: 3000\n  ladder_1d: [2400, 3000, 3600]\n"
               "  quick_1d: [2400, 3000, 3600]\n"
               "InitialConditions:\n  gamma: 1.4\n  rho_left: 1.0\n  p_left: 1.0\n"
               "  rho_right: 0.125\n  p_right: 0.1\n  x_min: -0.5\n  x_diaphragm: 0.0\n"
               "  x_max: 0.5\nMetrics:\n  profile: x\n  bins: 50\n  x_window: [-0.4, 0.4]\n");
    write_text(dir_.path / "cases" / "gates.yaml",
               "- id: resume-momentum\n  case: sod\n  dim: 1\n  resolution: 3000\n"
               "  quantity: conservation\n  metric: momentum\n  max: 1.0e-12\n  reason: r\n"
               "- id: resume-l1\n  case: sod\n  dim: 1\n  resolution: 3600\n  quantity: norm\n"
               "  field: rho\n  norm: L1\n  max: 2.0e-3\n  reason: r\n"
               "- id: resume-order\n  case: sod\n  dim: 1\n  ladder: [2400, 3000, 3600]\n"
               "  quantity: order\n  field: rho\n  norm: L1\n  min: 0.5\n  reason: r\n");
  }

  // One thread in one process at a time: the runs are then reproducible to the bit, and a kill
  // finds the suite between two known runs.
  std::vector<std::string> arguments(const fs::path& out, bool resume) const {
    std::vector<std::string> a = {"verify",    "--cases",    (dir_.path / "cases").string(),
                                  "--out",     out.string(), "--no-report",
                                  "--quiet",   "--jobs",     "1",
                                  "--threads", "1"};
    if (resume) a.push_back("--resume");
    return a;
  }

  std::string command(const fs::path& out, bool resume) const {
    std::string text;
    for (const auto& a : arguments(out, resume)) text += (text.empty() ? "" : " ") + a;
    return text;
  }

  // The uninterrupted suite, the oracle.
  nlohmann::json uninterrupted() {
    const auto r = shockbench::testing::run_shockbench(command(dir_.path / "whole", false));
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    return nlohmann::json::parse(read_whole(dir_.path / "whole" / "results.json"));
  }

  // The run folders under OUT/runs/ (every one a finished or failed run).
  static std::set<std::string> finished(const fs::path& out) {
    std::set<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "runs", ec)) {
      const std::string name = e.path().filename().string();
      if (name != ".partial" && fs::exists(e.path() / "run.json")) names.insert(name);
    }
    return names;
  }

  // Polls until at least one run has finished and the next one's process has started; returns
  // the processes of the runs in progress then (none if the suite ended or a minute went by).
  static std::vector<pid_t> wait_for_the_second_run(const fs::path& out, Suite& suite) {
    // Generous: under the sanitizers of the debug preset the first run takes minutes.
    const auto deadline = Clock::now() + std::chrono::seconds(900);
    while (Clock::now() < deadline && !suite.ended()) {
      if (!finished(out).empty()) {
        const auto running = suite.runs();
        if (!running.empty()) return running;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return {};
  }

  // The run folders' run.json texts and modification times.
  static std::map<std::string, std::pair<std::string, fs::file_time_type>> stamps(
      const fs::path& out, const std::set<std::string>& names) {
    std::map<std::string, std::pair<std::string, fs::file_time_type>> s;
    for (const auto& n : names) {
      const fs::path f = out / "runs" / n / "run.json";
      s[n] = {read_whole(f), fs::last_write_time(f)};
    }
    return s;
  }

  // results.json of OUT equals the oracle's apart from the timing keys, gate by gate too.
  static void expect_same_results(const fs::path& out, const nlohmann::json& oracle) {
    ASSERT_TRUE(fs::exists(out / "results.json"));
    const auto results = nlohmann::json::parse(read_whole(out / "results.json"));
    const auto a = without_timings(oracle), b = without_timings(results);
    EXPECT_EQ(a, b) << "results.json differs from the uninterrupted suite's beyond its timings: "
                    << nlohmann::json::diff(a, b).dump(1);
    EXPECT_EQ(verdicts(results), verdicts(oracle));
    EXPECT_EQ(results["totals"]["runs_ok"], kRuns);
  }

  TemporaryFolder dir_{"shockbench_verify_resume"};
};

TEST_F(VerifyResume, AKilledProgramLeavesNoProcessAndResumeKeepsItsFinishedRuns) {
  const nlohmann::json oracle = uninterrupted();
  ASSERT_EQ(oracle["runs"].size(), kRuns);
  const fs::path out = dir_.path / "killed";
  Suite suite(arguments(out, false), dir_.path / "killed.log");
  ASSERT_GT(suite.pid(), 0);
  ASSERT_FALSE(wait_for_the_second_run(out, suite).empty()) << read_whole(dir_.path / "killed.log");
  ASSERT_EQ(::kill(suite.pid(), SIGKILL), 0);
  EXPECT_EQ(suite.wait(), 128 + SIGKILL);

  // The run in progress must die with the program: an orphan would finish its run into
  // runs/.partial, where a --resume started meanwhile makes the same run.
  const auto at_kill = listing(out);
  const auto grace = Clock::now() + std::chrono::milliseconds(500);
  while (!alive_in_group(suite.pid()).empty() && Clock::now() < grace) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto survivors = alive_in_group(suite.pid());
  EXPECT_TRUE(survivors.empty()) << survivors.size() << " run(s) outlived the killed program";
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!alive_in_group(suite.pid()).empty() && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(changes(at_kill, listing(out)), "")
      << "a process went on writing into the killed suite's folder";

  const std::set<std::string> kept = finished(out);
  ASSERT_GE(kept.size(), 1u);
  ASSERT_LT(kept.size(), kRuns);
  EXPECT_FALSE(fs::exists(out / "results.json")) << "results.json of a suite that never ended";
  for (const auto& [name, entry] : listing(out)) {
    EXPECT_EQ(name.find("results.json"), std::string::npos) << name;
  }
  const auto kept_stamps = stamps(out, kept);

  const auto r = shockbench::testing::run_shockbench(command(out, true));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(stamps(out, kept), kept_stamps) << "--resume made a finished run again";
  EXPECT_EQ(finished(out).size(), kRuns);
  EXPECT_FALSE(fs::exists(out / "runs" / ".partial")) << "the killed run's leftovers stayed";
  expect_same_results(out, oracle);
}

TEST_F(VerifyResume, AKilledRunFailsAloneAndResumeMakesItAgain) {
  const nlohmann::json oracle = uninterrupted();
  ASSERT_EQ(oracle["runs"].size(), kRuns);
  const fs::path out = dir_.path / "run_killed";
  Suite suite(arguments(out, false), dir_.path / "run_killed.log");
  ASSERT_GT(suite.pid(), 0);
  const auto running = wait_for_the_second_run(out, suite);
  ASSERT_EQ(running.size(), 1u) << "with --jobs 1 one run is in progress";
  const std::string victim_command = command_line(running[0]);
  ASSERT_EQ(::kill(running[0], SIGKILL), 0);
  EXPECT_EQ(suite.wait(), 1) << "a failed run fails the suite: "
                             << read_whole(dir_.path / "run_killed.log");

  const auto results = nlohmann::json::parse(read_whole(out / "results.json"));
  std::set<std::string> failed, ok;
  for (const auto& run : results["runs"]) {
    const std::string name = fs::path(run["folder"].get<std::string>()).filename().string();
    (run["status"] == "ok" ? ok : failed).insert(name);
  }
  ASSERT_EQ(failed.size(), 1u) << results["runs"].dump(1);
  const std::string victim = *failed.begin();
  EXPECT_NE(victim_command.find(victim), std::string::npos)
      << victim << " failed, but the killed process was " << victim_command;
  for (const auto& run : results["runs"]) {
    if (run["status"] == "failed") {
      EXPECT_EQ(run["error"], "the run process was killed by signal 9");
    }
  }
  EXPECT_EQ(ok.size(), kRuns - 1);
  const auto kept_stamps = stamps(out, ok);

  const auto r = shockbench::testing::run_shockbench(command(out, true));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(stamps(out, ok), kept_stamps) << "--resume made a finished run again";
  const auto redone = nlohmann::json::parse(read_whole(out / "runs" / victim / "run.json"));
  EXPECT_EQ(redone["status"], "ok") << "--resume kept the killed run";
  expect_same_results(out, oracle);
}

}  // namespace
