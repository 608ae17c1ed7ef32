#pragma once
// One recorded performance run (`shockbench perf record`): Google Benchmark's JSON of every suite
// plus the context of the run, in one JSON file of the history folder. This header is the model
// and its parser; history.hpp reads and writes the folder.
//
// File layout (schema 1):
//   {"shockbench_perf_record": 1,               marker and schema version
//    "recorded_at": "2026-12-14T02:15:00Z",     UTC
//    "context": {"git_commit", "git_commit_date", "git_dirty", "compiler", "cxx_flags",
//                "hot_flags", "build_type", "cpu_model", "logical_cpus", "threads",
//                "load_average_before", "load_average_after", "host"},
//    "options": {"repetitions", "filter", "min_time", "suites"},
//    "suites": [{"suite": "kernels", "executable": "bench_kernels", "exit_status": 0,
//                "google_benchmark": {...the suite's --benchmark_out JSON, unchanged but for
//                                     context.executable, reduced to the file name...}}]}
// Every repetition is kept (run_type "iteration"): the U test needs the samples, not only the
// aggregates Google Benchmark adds.

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace shockbench::perf {

inline constexpr const char* perf_record_marker = "shockbench_perf_record";
inline constexpr int perf_record_schema = 1;
// The suite whose benchmarks measure the machine, not the code (perf/control): the denominator of
// the control normalisation, and never a regression of the code.
inline constexpr std::string_view control_suite = "control";

// The repetitions of one benchmark in one record.
struct BenchmarkRuns {
  std::string suite;  // "kernels" for bench_kernels
  std::string name;   // Google Benchmark run_name, e.g. "kernel_value_gradient/cubic/3D"
  std::vector<double> real_time_ns;  // per repetition, wall-clock time per iteration [ns]
  std::vector<double> cpu_time_ns;   // per repetition, CPU time per iteration [ns]
  std::map<std::string, std::vector<double>> counters;  // user counters, per repetition, as written
  std::string error;  // Google Benchmark's error_message when the benchmark failed its own check
  bool is_control() const { return suite == control_suite; }
};

struct PerfRecord {
  std::filesystem::path file;  // where it was read from (empty when parsed from memory)
  std::string recorded_at;     // ISO 8601 UTC
  std::string commit;          // git commit, or "unknown"
  std::string commit_date;     // ISO 8601 commit date, or "" when unknown
  nlohmann::json context;      // everything else about the run, as written
  std::vector<BenchmarkRuns> benchmarks;
  std::vector<std::string> failed_suites;  // suites that exited non-zero or wrote no JSON
  const BenchmarkRuns* find(std::string_view name) const;
};

// A file that is not a readable record; what() is the reason, without the file name.
class PerfRecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The iterations of a Google Benchmark JSON document (the "benchmarks" array), grouped by run
// name in order of first appearance; aggregates (mean, median, ...) are dropped. Times are
// converted to ns from each entry's time_unit. Throws PerfRecordError on a malformed entry.
std::vector<BenchmarkRuns> benchmarks_from_google_json(const nlohmann::json& google_benchmark,
                                                       std::string_view suite);

// Parses a whole record; throws PerfRecordError naming the first problem (missing marker, newer
// schema, a field of the wrong type).
PerfRecord perf_record_from_json(const nlohmann::json& record);

// Reads and parses one file; throws PerfRecordError (empty file, not JSON, not a record).
PerfRecord read_perf_record(const std::filesystem::path& file);

}  // namespace shockbench::perf
