#pragma once
// Throughput targets (perf/targets.yaml): what the dashboard draws as lines on the plots and
// lists with met / missed. A target bounds one quantity of one benchmark, by exact run name:
//
//   targets:
//     - label: kernel + gradient, 3D              shown on the dashboard
//       benchmark: kernel_value_gradient/cubic/3D Google Benchmark run name
//       quantity: time/pair   a user counter of the benchmark, or cpu_time / real_time [ns]
//       scale: 1e9            factor from the quantity to the unit shown (s -> ns)
//       unit: ns/pair         the unit shown
//       max: 1.5              bound, in `unit`: the median must be at most this
//     - label: cell list vs nanoflann, 3D
//       benchmark: CellListBuildAndLists/3D/...
//       baseline: KdTreeBuildAndLists/3D/...   same record, same quantity
//       quantity: s_per_particle
//       min_speedup: 8        median(baseline) / median(benchmark) must be at least this
//
// Each entry has exactly one of max and min_speedup (min_speedup needs baseline). Unknown keys
// are errors, so a misspelt bound cannot be silently ignored.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <shockbench/perf/record.hpp>

namespace shockbench::perf {

struct PerfTarget {
  std::string label;
  std::string benchmark;
  std::string quantity = "cpu_time";
  double scale = 1.0;
  std::string unit = "ns";
  std::optional<double> max;          // bound on median(quantity) * scale
  std::string baseline;               // for min_speedup
  std::optional<double> min_speedup;  // bound on median(baseline) / median(benchmark)
};

// Parses the YAML text; `source` names the file in errors. Throws std::invalid_argument naming
// the source, the entry and the key.
std::vector<PerfTarget> perf_targets_from_yaml(std::string_view text, const std::string& source);
std::vector<PerfTarget> read_perf_targets(const std::filesystem::path& file);

// The per-repetition values of `quantity` (a counter, or cpu_time / real_time in ns) times
// `scale`; empty when the benchmark does not have that quantity.
std::vector<double> quantity_samples(const BenchmarkRuns& runs, const std::string& quantity,
                                     double scale);

struct TargetStatus {
  bool has_data = false;  // the record has the benchmark (and the baseline) with samples
  double value = 0.0;     // the median in `unit`, or the speedup
  bool met = false;
};
TargetStatus evaluate_target(const PerfTarget& target, const PerfRecord& record);

}  // namespace shockbench::perf
