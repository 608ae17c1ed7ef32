#pragma once
// Where `shockbench perf` and `verify` find things by default. All defaults come from the build
// (compile definitions set in verification/CMakeLists.txt) and can be overridden:
//   history folder   --history DIR      default <source>/perf/history
//   targets file     --targets FILE     default <source>/perf/targets.yaml
//   dashboard output --out DIR          default <source>/out/perf-dashboard
//   benchmark suites --bin DIR          default the folder of the shockbench executable
//   report scripts   SHOCKBENCH_REPORTS default <source>/reports (the folder holding the
//                                       shockbench_reports package)
//   Python           SHOCKBENCH_PYTHON  default the build's SHOCKBENCH_PYTHON (/usr/bin/python3)
// <source> is the source tree this program was built from.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <shockbench/verification/suite/process.hpp>

namespace shockbench::app {

inline std::filesystem::path source_dir() {
  return SHOCKBENCH_SOURCE_DIR;
}
inline std::string default_history_dir() {
  return (source_dir() / "perf" / "history").string();
}
inline std::string default_targets_file() {
  return (source_dir() / "perf" / "targets.yaml").string();
}
inline std::string default_dashboard_dir() {
  return (source_dir() / "out" / "perf-dashboard").string();
}
inline std::string environment_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? std::string(v) : fallback;
}
inline std::string reports_dir() {
  return environment_or("SHOCKBENCH_REPORTS", (source_dir() / "reports").string());
}
inline std::string python_interpreter() {
  return environment_or("SHOCKBENCH_PYTHON", SHOCKBENCH_DEFAULT_PYTHON);
}
// Runs `python -m shockbench_reports ARGS...` with the build's interpreter and the reports
// package on PYTHONPATH, drawing off screen; its standard output goes to our standard error.
inline verification::ProcessResult run_reports_module(const std::vector<std::string>& args) {
  verification::ProcessOptions po;
  po.stdout_to_stderr = true;
  po.environment = {{"PYTHONPATH", reports_dir()}, {"MPLBACKEND", "Agg"}};
  std::vector<std::string> argv = {python_interpreter(), "-m", "shockbench_reports"};
  argv.insert(argv.end(), args.begin(), args.end());
  return verification::run_process(argv, po);
}

// This program's own path (its runs are children of it, whatever its file is called); "shockbench"
// in the working directory if /proc is not there.
inline std::filesystem::path executable_path() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::current_path() / "shockbench" : self;
}

// The folder of the running executable, where the bench_* suites are built next to it.
inline std::filesystem::path executable_dir() {
  return executable_path().parent_path();
}

// `perf record` (perf_record_command.cpp), registered by add_perf_command.
void add_perf_record(CLI::App& perf);

}  // namespace shockbench::app
