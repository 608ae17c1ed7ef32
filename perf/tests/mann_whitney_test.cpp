// The two-sided Mann–Whitney U test against published examples and a brute-force oracle:
// - scipy.stats.mannwhitneyu documentation (after Shier 2004, "Statistics: 2.3 The Mann-Whitney
//   U Test"): males [19, 22, 16, 29, 24], females [20, 11, 17, 12]; printed U1 = 17.0, exact
//   p = 0.1111111111111111, asymptotic p = 0.11134688653314041, without continuity correction
//   p = 0.0864107329737.
// - NAG Library g08amc / g08ahf example program (samples of 16 and 23 with ties): printed
//   "Test statistic = 86.0000, Normal Statistic = -2.8039, Approx. tail probability = 0.0025"
//   (lower tail, tie-corrected variance, continuity correction).
// - the exact null distribution enumerated over all C(9, 4) rank assignments.

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/perf/mann_whitney.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

const std::vector<double> males{19, 22, 16, 29, 24};
const std::vector<double> females{20, 11, 17, 12};

TEST(MannWhitney, ScipyExampleExact) {
  const auto r = mann_whitney_u(males, females, MannWhitneyMethod::exact);
  EXPECT_TRUE(close_abs(r.u1, 17.0, 0.0, "U1 (scipy docs: 17.0)"));
  EXPECT_TRUE(close_abs(r.u2, 3.0, 0.0, "U2 (scipy docs: 3.0)"));
  EXPECT_TRUE(close_rel(r.p_value, 0.1111111111111111, 1e-14, "exact p (scipy docs)"));
  EXPECT_TRUE(r.exact);
  EXPECT_FALSE(r.ties);
}

TEST(MannWhitney, ScipyExampleAsymptoticWithAndWithoutContinuityCorrection) {
  const auto with = mann_whitney_u(males, females, MannWhitneyMethod::asymptotic, true);
  EXPECT_TRUE(close_rel(with.p_value, 0.11134688653314041, 1e-12, "asymptotic p (scipy docs)"));
  EXPECT_FALSE(with.exact);
  const auto without = mann_whitney_u(males, females, MannWhitneyMethod::asymptotic, false);
  EXPECT_TRUE(close_rel(without.p_value, 0.0864107329737, 1e-11, "no continuity (scipy docs)"));
}

TEST(MannWhitney, AutomaticIsExactForSmallSamplesWithoutTies) {
  const auto r = mann_whitney_u(males, females);
  EXPECT_TRUE(r.exact);
  EXPECT_TRUE(close_rel(r.p_value, 0.1111111111111111, 1e-14, "automatic p"));
}

TEST(MannWhitney, NagExampleWithTiesUsesTieCorrectedNormalApproximation) {
  const std::vector<double> x{13, 6, 12, 7, 12, 7, 10, 7, 10, 7, 16, 7, 10, 8, 9, 8};
  const std::vector<double> y{17, 6,  10, 8,  15, 8,  15, 10, 15, 10, 14, 10,
                              14, 11, 14, 11, 13, 12, 13, 12, 13, 12, 12};
  const auto r = mann_whitney_u(x, y);
  EXPECT_TRUE(r.ties);
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(close_abs(r.u1, 86.0, 0.0, "U (NAG: 86.0000)"));
  EXPECT_TRUE(close_abs(r.z, -2.8039, 5e-5, "z (NAG: -2.8039)"));
  // NAG prints the lower tail, 0.0025 to four places; the two-sided p is twice it.
  EXPECT_TRUE(close_abs(r.p_value / 2, 0.0025, 5e-5, "one tail (NAG: 0.0025)"));
}

TEST(MannWhitney, CompleteSeparationGivesTwoOverBinomial) {
  // Only the two extreme orderings of C(6, 3) = 20 are as extreme as this one: p = 2 / 20.
  const std::vector<double> a{1, 2, 3}, b{4, 5, 6};
  const auto r = mann_whitney_u(a, b);
  EXPECT_TRUE(close_abs(r.u1, 0.0, 0.0, "U1"));
  EXPECT_TRUE(close_rel(r.p_value, 0.1, 1e-14, "p = 2/20"));
  EXPECT_TRUE(close_rel(mann_whitney_smallest_p(3, 3), 0.1, 1e-14, "smallest p, 3 + 3"));
  // Five repetitions each (perf record's default): 2 / C(10, 5) = 2 / 252.
  const std::vector<double> c{1, 2, 3, 4, 5}, d{6, 7, 8, 9, 10};
  EXPECT_TRUE(close_rel(mann_whitney_u(d, c).p_value, 2.0 / 252.0, 1e-14, "p = 2/252"));
  EXPECT_TRUE(close_rel(mann_whitney_smallest_p(5, 5), 2.0 / 252.0, 1e-14, "smallest p, 5 + 5"));
}

TEST(MannWhitney, SwappingTheSamplesSwapsUAndKeepsP) {
  const auto a = mann_whitney_u(males, females);
  const auto b = mann_whitney_u(females, males);
  EXPECT_EQ(a.u1, b.u2);
  EXPECT_EQ(a.u2, b.u1);
  EXPECT_TRUE(close_rel(a.p_value, b.p_value, 1e-15, "p symmetric"));
}

// Every assignment of the ranks 1..9 to a sample of 4 and one of 5: the p-value of each must be
// the share of assignments at least as extreme, counted directly.
TEST(MannWhitney, ExactDistributionMatchesEnumeration) {
  constexpr int n = 9, n1 = 4;
  std::vector<double> u_of_subset;
  std::vector<std::vector<int>> subsets;
  for (int mask = 0; mask < (1 << n); ++mask) {
    if (__builtin_popcount(static_cast<unsigned>(mask)) != n1) continue;
    std::vector<int> s;
    double rank_sum = 0;
    for (int i = 0; i < n; ++i) {
      if (mask & (1 << i)) {
        s.push_back(i + 1);
        rank_sum += i + 1;
      }
    }
    subsets.push_back(s);
    u_of_subset.push_back(rank_sum - n1 * (n1 + 1) / 2.0);
  }
  ASSERT_EQ(subsets.size(), 126u);  // C(9, 4)
  const double u_total = n1 * (n - n1);
  for (std::size_t k = 0; k < subsets.size(); ++k) {
    std::vector<double> x, y;
    for (int v = 1; v <= n; ++v) {
      const bool in_x = std::find(subsets[k].begin(), subsets[k].end(), v) != subsets[k].end();
      (in_x ? x : y).push_back(v);
    }
    const double u_max = std::max(u_of_subset[k], u_total - u_of_subset[k]);
    const double count = static_cast<double>(std::count_if(u_of_subset.begin(), u_of_subset.end(),
                                                           [&](double u) { return u >= u_max; }));
    const double expected = std::min(1.0, 2.0 * count / 126.0);
    const auto r = mann_whitney_u(x, y, MannWhitneyMethod::exact);
    ASSERT_TRUE(close_rel(r.p_value, expected, 1e-13, "exact p against enumeration"));
  }
}

TEST(MannWhitney, AllValuesEqualGivesPOne) {
  const std::vector<double> a{5, 5, 5}, b{5, 5, 5, 5};
  const auto r = mann_whitney_u(a, b);
  EXPECT_TRUE(r.ties);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_EQ(r.u1, 6.0);  // half of n1 n2 = 12
}

TEST(MannWhitney, BadInputThrows) {
  const std::vector<double> empty, one{1.0}, tied{1.0, 1.0};
  EXPECT_THROW(mann_whitney_u(empty, one), std::invalid_argument);
  EXPECT_THROW(mann_whitney_u(tied, one, MannWhitneyMethod::exact), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::perf
