#pragma once
// Order statistics of a small sample (the repetitions of one benchmark): median and quartiles.
// Quantiles are Hyndman & Fan (1996) definition 7, linear interpolation between order statistics
// at position (n - 1) q, the default of numpy.percentile and R's quantile(), so the dashboard and
// anyone checking by hand agree with the values written here.

#include <cstddef>
#include <span>

namespace shockbench::perf {

// The q-quantile (0 <= q <= 1) of `values` (any order, not modified). Throws
// std::invalid_argument for an empty sample, a non-finite value or q outside [0, 1].
double quantile(std::span<const double> values, double q);
double median(std::span<const double> values);

// Median with the interquartile range [q1, q3] (the band drawn on the dashboard).
struct SampleSummary {
  std::size_t n = 0;
  double median = 0.0;
  double q1 = 0.0;
  double q3 = 0.0;
  double min = 0.0;
  double max = 0.0;
};
SampleSummary summarize(std::span<const double> values);

}  // namespace shockbench::perf
