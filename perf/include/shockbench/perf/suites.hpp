#pragma once
// The benchmark suites `shockbench perf record` runs: every executable bench_<suite> in one
// folder (the build puts perf/<suite>/ there as bench_<suite>), so a new suite joins the history
// without a code change. Each runs as a separate process with Google Benchmark's own flags.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shockbench::perf {

struct BenchmarkSuite {
  std::string name;                  // "kernels"
  std::filesystem::path executable;  // <dir>/bench_kernels
};

// The executables bench_* of `dir`, by name, with the control suite first. Throws
// std::runtime_error when `dir` is not a folder.
std::vector<BenchmarkSuite> find_benchmark_suites(const std::filesystem::path& dir);

// The suites named in `names` (all of `found` when empty), always with the control suite.
// Throws std::invalid_argument naming --suites, the unknown name and the suites found, or when
// the control suite is not among `found`.
std::vector<BenchmarkSuite> select_suites(const std::vector<BenchmarkSuite>& found,
                                          const std::vector<std::string>& names);

struct BenchmarkRunOptions {
  int repetitions = 5;             // --benchmark_repetitions, >= 1
  std::string filter;              // --benchmark_filter; empty: every benchmark
  std::optional<double> min_time;  // --benchmark_min_time [s]
  int threads = 1;                 // OMP_NUM_THREADS of the suite process
  std::filesystem::path scratch;   // folder for the suite's temporary JSON output
};

// Google Benchmark's command line for one run writing JSON to `out_file`. Repetitions are kept
// (no --benchmark_report_aggregates_only), the console shows only the aggregates.
std::vector<std::string> suite_arguments(const BenchmarkRunOptions& options,
                                         const std::filesystem::path& out_file);

struct SuiteRun {
  int exit_status = 0;
  nlohmann::json google_benchmark;             // the suite's JSON output; null when it wrote none
  std::string error;                           // why the run failed, empty on success
  std::vector<std::string> failed_benchmarks;  // benchmarks that reported error_occurred
};

// The benchmark names of the suite that `filter` selects (--benchmark_list_tests); throws
// std::runtime_error when the suite cannot list them.
std::vector<std::string> list_suite_benchmarks(const BenchmarkSuite& suite,
                                               const std::string& filter);

// Runs the suite, its console output going to our standard error. Never throws for a failing
// suite: the failure is in the result.
SuiteRun run_suite(const BenchmarkSuite& suite, const BenchmarkRunOptions& options);

}  // namespace shockbench::perf
