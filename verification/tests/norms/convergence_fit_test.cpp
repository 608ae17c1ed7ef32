#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/verification/norms/convergence_fit.hpp>

namespace shockbench::verification {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

TEST(ConvergenceFit, ExactPowerLawGivesItsOrder) {
  const std::vector<double> h{0.01, 0.005, 0.0025, 0.00125};
  for (double p : {0.5, 1.0, 2.0}) {
    std::vector<double> e;
    for (double x : h) e.push_back(3.0 * std::pow(x, p));
    const auto fit = fit_convergence(h, e);
    EXPECT_TRUE(close_rel(fit.order, p, 1e-12, "order"));
    EXPECT_TRUE(close_rel(std::exp(fit.log_constant), 3.0, 1e-10, "constant"));
    EXPECT_TRUE(close_abs(fit.r_squared, 1.0, 1e-12, "R^2"));
    EXPECT_TRUE(close_abs(fit.standard_error, 0.0, 1e-10, "standard error"));
    ASSERT_EQ(fit.pair_rates.size(), 3u);
    for (double r : fit.pair_rates) EXPECT_TRUE(close_rel(r, p, 1e-12, "pair rate"));
  }
}

// h = 1, 1/2, 1/4, 1/8 and log-noise eps = (a, -a, -a, a), which is orthogonal to both the
// constant and log h, so the least-squares slope stays exactly p while the residual sum of
// squares is 4 a^2. Then sxx = 5 ln(2)^2, SE = sqrt(4a^2 / 2 / sxx), and the 95% interval is
// p +- t(0.975, 2) SE with t(0.975, 2) = 4.302652729911275 (Student t table).
TEST(ConvergenceFit, NoisySeriesHasKnownSlopeStandardErrorAndInterval) {
  const double p = 1.0, a = 0.1;
  const std::vector<double> h{1.0, 0.5, 0.25, 0.125};
  const std::vector<double> eps{a, -a, -a, a};
  std::vector<double> e;
  for (std::size_t k = 0; k < h.size(); ++k)
    e.push_back(2.0 * std::pow(h[k], p) * std::exp(eps[k]));
  const auto fit = fit_convergence(h, e);
  const double sxx = 5.0 * std::log(2.0) * std::log(2.0);
  const double se = std::sqrt(4.0 * a * a / 2.0 / sxx);
  EXPECT_TRUE(close_rel(fit.order, p, 1e-12, "slope"));
  EXPECT_TRUE(close_rel(fit.standard_error, se, 1e-12, "standard error"));
  EXPECT_TRUE(close_rel(fit.ci95_high - fit.order, 4.302652729911275 * se, 1e-9, "CI half-width"));
  const double syy = sxx * p * p + 4 * a * a;  // total sum of squares (noise orthogonal to fit)
  EXPECT_TRUE(close_rel(fit.r_squared, 1.0 - 4 * a * a / syy, 1e-12, "R^2"));
  // The pair rates see the noise: (log(e0/e1)) / log 2 = p + 2a / ln 2 for the first pair.
  EXPECT_TRUE(close_rel(fit.pair_rates[0], p + 2 * a / std::log(2.0), 1e-12, "first pair"));
  EXPECT_TRUE(close_rel(fit.pair_rates[1], p, 1e-12, "middle pair"));
}

TEST(ConvergenceFit, TwoPointsHaveNoUncertaintyAndBadInputThrows) {
  const auto fit = fit_convergence(std::vector<double>{0.1, 0.05}, std::vector<double>{0.4, 0.1});
  EXPECT_TRUE(close_rel(fit.order, 2.0, 1e-12, "order"));
  EXPECT_TRUE(std::isinf(fit.standard_error));
  EXPECT_THROW(fit_convergence(std::vector<double>{0.1}, std::vector<double>{0.1}),
               std::invalid_argument);
  EXPECT_THROW(fit_convergence(std::vector<double>{0.1, 0.1}, std::vector<double>{1, 2}),
               std::invalid_argument);
  EXPECT_THROW(fit_convergence(std::vector<double>{0.1, 0.05}, std::vector<double>{0.0, 1}),
               std::invalid_argument);
}

// Differences D_k = C h_k^p between successive resolutions of ratio 2 give rate p.
TEST(SelfConvergence, DifferencesOfAPowerLawGiveItsOrder) {
  const std::vector<double> h{0.04, 0.02, 0.01, 0.005};
  const std::vector<double> d{std::pow(0.04, 1.5), std::pow(0.02, 1.5), std::pow(0.01, 1.5)};
  const auto rates = self_convergence_rates(h, d);
  ASSERT_EQ(rates.size(), 2u);
  for (double r : rates) EXPECT_TRUE(close_rel(r, 1.5, 1e-12, "self-convergence rate"));
  EXPECT_THROW(self_convergence_rates(h, std::vector<double>{1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::verification
