// Median and quartiles (Hyndman & Fan 1996, definition 7: linear interpolation at (n - 1) q,
// numpy.percentile's default), on samples whose answers follow from the definition by hand or
// are printed in numpy's documentation.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/perf/sample_statistics.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_abs;

TEST(SampleStatistics, MedianOfNumpyDocumentationExample) {
  // numpy.percentile documentation: a = [[10, 7, 4], [3, 2, 1]]; np.percentile(a, 50) -> 3.5
  const std::vector<double> a{10, 7, 4, 3, 2, 1};
  EXPECT_TRUE(close_abs(median(a), 3.5, 0.0, "median"));
}

TEST(SampleStatistics, QuartilesInterpolateBetweenOrderStatistics) {
  // n = 4: position (n - 1) q = 0.75 for q1 -> 1 + 0.75 (2 - 1) = 1.75; 2.25 for q3 -> 3.25.
  const std::vector<double> v{4, 1, 3, 2};
  const SampleSummary s = summarize(v);
  EXPECT_EQ(s.n, 4u);
  EXPECT_TRUE(close_abs(s.median, 2.5, 0.0, "median"));
  EXPECT_TRUE(close_abs(s.q1, 1.75, 0.0, "q1"));
  EXPECT_TRUE(close_abs(s.q3, 3.25, 0.0, "q3"));
  EXPECT_TRUE(close_abs(s.min, 1.0, 0.0, "min"));
  EXPECT_TRUE(close_abs(s.max, 4.0, 0.0, "max"));
}

TEST(SampleStatistics, OddSampleHasExactOrderStatistics) {
  // n = 5: positions 1, 2, 3 are integers, so q1, median, q3 are the 2nd, 3rd and 4th values.
  const std::vector<double> v{50, 10, 40, 20, 30};
  const SampleSummary s = summarize(v);
  EXPECT_TRUE(close_abs(s.q1, 20.0, 0.0, "q1"));
  EXPECT_TRUE(close_abs(s.median, 30.0, 0.0, "median"));
  EXPECT_TRUE(close_abs(s.q3, 40.0, 0.0, "q3"));
  EXPECT_TRUE(close_abs(quantile(v, 0.0), 10.0, 0.0, "q = 0"));
  EXPECT_TRUE(close_abs(quantile(v, 1.0), 50.0, 0.0, "q = 1"));
  EXPECT_TRUE(close_abs(quantile(v, 0.1), 14.0, 1e-12, "q = 0.1: 10 + 0.4 * 10"));
}

TEST(SampleStatistics, SingleValueIsEveryQuantile) {
  const std::vector<double> v{7.5};
  const SampleSummary s = summarize(v);
  EXPECT_EQ(s.median, 7.5);
  EXPECT_EQ(s.q1, 7.5);
  EXPECT_EQ(s.q3, 7.5);
}

TEST(SampleStatistics, BadInputThrows) {
  const std::vector<double> empty;
  EXPECT_THROW(median(empty), std::invalid_argument);
  const std::vector<double> with_nan{1.0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(summarize(with_nan), std::invalid_argument);
  const std::vector<double> v{1, 2};
  EXPECT_THROW(quantile(v, 1.5), std::invalid_argument);
  EXPECT_THROW(quantile(v, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::perf
