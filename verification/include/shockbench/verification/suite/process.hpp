#pragma once
// Running another program (a benchmark suite, git, the report scripts) without a shell, so no
// argument is ever re-parsed: fork + execvp with an explicit argument vector.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shockbench::verification {

struct ProcessOptions {
  // Added to (or replacing in) the inherited environment, e.g. {"OMP_NUM_THREADS", "1"}.
  std::vector<std::pair<std::string, std::string>> environment;
  // Leave out what an MPI launcher set for this process: the child is a program of its own, not
  // a rank of this job.
  bool without_launcher_environment = false;
  bool capture_stdout = false;    // collect standard output into ProcessResult::out
  bool stdout_to_stderr = false;  // else send the child's standard output to our standard error
  bool quiet_stderr = false;      // discard the child's standard error
  std::optional<std::filesystem::path> working_directory;
};

struct ProcessResult {
  int status = -1;  // exit status; 128 + signal when killed; -1 when it could not be started
  std::string out;  // standard output, when captured
};

// argv[0] is looked up in PATH unless it contains a '/'. The child is killed (SIGKILL) if this
// process dies first. Never throws for a failing program; throws std::invalid_argument for an
// empty argv and std::runtime_error when no process can be created at all.
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace shockbench::verification
