#pragma once
// Noise-aware comparison of two performance records, after Google Benchmark's compare.py: per
// benchmark the ratio of the medians over the repetitions and a two-sided Mann–Whitney U test of
// the repetitions, turned into a verdict:
//   slower    new/base median ratio > 1 + threshold and p < alpha
//   faster    new/base median ratio < 1 - threshold and p < alpha
//   unchanged otherwise (within the noise threshold, or not significant)
// Defaults: threshold 5% and alpha = 0.05 (compare.py's alpha). With n repetitions on each side
// the U test cannot reach p < 0.05 below n = 4 (smallest p = 2 / C(2n, n)); such rows are flagged.
//
// Control normalisation: the control time of a record is the geometric mean of the medians of
// its control benchmarks (suite "control": a memory triad and a dependent compute loop, measured
// in the same run). Normalised comparison divides every sample of a record by its control time,
// so a machine that is uniformly slower at that moment does not show as a regression. Control
// benchmarks themselves are always compared raw and never count as a regression of the code.

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <shockbench/perf/mann_whitney.hpp>
#include <shockbench/perf/record.hpp>
#include <shockbench/perf/sample_statistics.hpp>

namespace shockbench::perf {

enum class PerfMetric { cpu_time, real_time };
std::string_view metric_name(PerfMetric metric);
// "cpu_time" or "real_time"; throws std::invalid_argument naming --metric otherwise.
PerfMetric parse_metric(std::string_view text);

struct CompareOptions {
  double threshold = 0.05;  // noise threshold on the median ratio, 0 <= threshold < 1
  double alpha = 0.05;      // significance level of the U test, 0 < alpha < 1
  PerfMetric metric = PerfMetric::cpu_time;
  bool normalised = false;  // compare samples divided by each record's control time
  // Throws std::invalid_argument naming --threshold or --alpha and the allowed range.
  void validate() const;
};

enum class Verdict { faster, slower, unchanged };
std::string_view verdict_name(Verdict verdict);

// The per-repetition values of `metric` [ns per iteration].
const std::vector<double>& metric_samples(const BenchmarkRuns& runs, PerfMetric metric);

// Geometric mean of the median `metric` of the record's control benchmarks [ns]; NaN when the
// record has none (or they all failed).
double control_time(const PerfRecord& record, PerfMetric metric);

// The verdict rule above, on a median ratio and a p-value.
Verdict judge(double ratio, double p_value, const CompareOptions& options);

struct BenchmarkComparison {
  std::string name;
  std::string suite;
  bool control = false;  // a machine benchmark: informational, never a regression
  bool normalised = false;
  SampleSummary base;  // of the compared values (ns, or ns / control ns when normalised)
  SampleSummary next;
  double ratio = 1.0;  // next.median / base.median
  MannWhitneyResult test;
  bool enough_repetitions = true;  // the sample sizes allow p < alpha at all
  Verdict verdict = Verdict::unchanged;
};

struct PerfComparison {
  CompareOptions options;
  double base_control_ns = std::numeric_limits<double>::quiet_NaN();
  double next_control_ns = std::numeric_limits<double>::quiet_NaN();
  std::vector<BenchmarkComparison> rows;  // in the order of the new record
  std::vector<std::string> only_in_base;
  std::vector<std::string> only_in_next;
  std::vector<std::string> failed;  // "name: error" for a benchmark that failed in either record
  std::size_t count(Verdict verdict) const;  // over the benchmarks of the code (not control)
  bool has_regression() const;               // a benchmark of the code is slower
};

// Compares every benchmark present in both records with samples on both sides. Throws
// std::invalid_argument when options are out of range, or when normalised and a record has no
// control benchmark.
PerfComparison compare_records(const PerfRecord& base, const PerfRecord& next,
                               const CompareOptions& options);

}  // namespace shockbench::perf
