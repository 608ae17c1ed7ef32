#include <cmath>
#include <stdexcept>

#include <shockbench/perf/compare.hpp>

namespace shockbench::perf {

std::string_view metric_name(PerfMetric metric) {
  return metric == PerfMetric::cpu_time ? "cpu_time" : "real_time";
}

PerfMetric parse_metric(std::string_view text) {
  if (text == "cpu_time") return PerfMetric::cpu_time;
  if (text == "real_time") return PerfMetric::real_time;
  throw std::invalid_argument("--metric: '" + std::string(text)
                              + "' is not allowed (allowed: cpu_time, real_time)");
}

void CompareOptions::validate() const {
  if (!(threshold >= 0.0 && threshold < 1.0)) {
    throw std::invalid_argument("--threshold: " + std::to_string(threshold)
                                + " must be in [0, 1) (a fraction: 0.05 is 5%)");
  }
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw std::invalid_argument("--alpha: " + std::to_string(alpha) + " must be in (0, 1)");
  }
}

std::string_view verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::faster:
      return "faster";
    case Verdict::slower:
      return "slower";
    case Verdict::unchanged:
      return "unchanged";
  }
  return "unchanged";
}

const std::vector<double>& metric_samples(const BenchmarkRuns& runs, PerfMetric metric) {
  return metric == PerfMetric::cpu_time ? runs.cpu_time_ns : runs.real_time_ns;
}

double control_time(const PerfRecord& record, PerfMetric metric) {
  double log_sum = 0.0;
  int count = 0;
  for (const auto& b : record.benchmarks) {
    const auto& samples = metric_samples(b, metric);
    if (!b.is_control() || samples.empty()) continue;
    const double m = median(samples);
    if (!(m > 0.0)) continue;
    log_sum += std::log(m);
    ++count;
  }
  return count ? std::exp(log_sum / count) : std::numeric_limits<double>::quiet_NaN();
}

Verdict judge(double ratio, double p_value, const CompareOptions& options) {
  if (!(p_value < options.alpha)) return Verdict::unchanged;
  if (ratio > 1.0 + options.threshold) return Verdict::slower;
  if (ratio < 1.0 - options.threshold) return Verdict::faster;
  return Verdict::unchanged;
}

std::size_t PerfComparison::count(Verdict verdict) const {
  std::size_t n = 0;
  for (const auto& r : rows) n += (!r.control && r.verdict == verdict) ? 1 : 0;
  return n;
}

bool PerfComparison::has_regression() const {
  return count(Verdict::slower) > 0;
}

PerfComparison compare_records(const PerfRecord& base, const PerfRecord& next,
                               const CompareOptions& options) {
  options.validate();
  PerfComparison c;
  c.options = options;
  c.base_control_ns = control_time(base, options.metric);
  c.next_control_ns = control_time(next, options.metric);
  if (options.normalised && !(c.base_control_ns > 0.0 && c.next_control_ns > 0.0)) {
    throw std::invalid_argument(
        "normalised comparison: a record has no control benchmark (suite control)");
  }
  for (const auto& b : base.benchmarks) {
    if (!next.find(b.name)) c.only_in_base.push_back(b.name);
  }
  for (const auto& n : next.benchmarks) {
    const BenchmarkRuns* b = base.find(n.name);
    if (!b) {
      c.only_in_next.push_back(n.name);
      continue;
    }
    if (!n.error.empty() || !b->error.empty()) {
      c.failed.push_back(n.name + ": " + (n.error.empty() ? "base: " + b->error : n.error));
      continue;
    }
    const auto& base_raw = metric_samples(*b, options.metric);
    const auto& next_raw = metric_samples(n, options.metric);
    if (base_raw.empty() || next_raw.empty()) {
      c.failed.push_back(n.name + ": no repetitions");
      continue;
    }
    BenchmarkComparison row;
    row.name = n.name;
    row.suite = n.suite;
    row.control = n.is_control();
    row.normalised = options.normalised && !row.control;
    std::vector<double> x = base_raw, y = next_raw;
    if (row.normalised) {
      for (double& v : x) v /= c.base_control_ns;
      for (double& v : y) v /= c.next_control_ns;
    }
    row.base = summarize(x);
    row.next = summarize(y);
    row.ratio = row.next.median / row.base.median;
    row.test = mann_whitney_u(x, y);
    row.enough_repetitions = mann_whitney_smallest_p(x.size(), y.size()) < options.alpha;
    row.verdict = judge(row.ratio, row.test.p_value, options);
    c.rows.push_back(std::move(row));
  }
  return c;
}

}  // namespace shockbench::perf
