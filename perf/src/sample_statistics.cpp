#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <shockbench/perf/sample_statistics.hpp>

namespace shockbench::perf {
namespace {

std::vector<double> sorted_copy(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("sample: empty (need at least one value)");
  std::vector<double> v(values.begin(), values.end());
  for (double x : v) {
    if (!std::isfinite(x)) {
      throw std::invalid_argument("sample: value " + std::to_string(x) + " is not finite");
    }
  }
  std::sort(v.begin(), v.end());
  return v;
}

// Definition 7 of Hyndman & Fan on an already sorted sample.
double sorted_quantile(const std::vector<double>& v, double q) {
  const double position = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double fraction = position - static_cast<double>(lo);
  return v[lo] + fraction * (v[hi] - v[lo]);
}

void check_q(double q) {
  if (!(q >= 0.0 && q <= 1.0)) {
    throw std::invalid_argument("quantile: q = " + std::to_string(q) + " must be in [0, 1]");
  }
}

}  // namespace

double quantile(std::span<const double> values, double q) {
  check_q(q);
  return sorted_quantile(sorted_copy(values), q);
}

double median(std::span<const double> values) {
  return quantile(values, 0.5);
}

SampleSummary summarize(std::span<const double> values) {
  const auto v = sorted_copy(values);
  SampleSummary s;
  s.n = v.size();
  s.median = sorted_quantile(v, 0.5);
  s.q1 = sorted_quantile(v, 0.25);
  s.q3 = sorted_quantile(v, 0.75);
  s.min = v.front();
  s.max = v.back();
  return s;
}

}  // namespace shockbench::perf
