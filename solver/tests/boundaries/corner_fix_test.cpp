#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/corner_fix.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

constexpr double kGamma = 1.4;

// Particles on a ring of radii around the step's top corner (0.6, 0.2), with post-shock-like
// states that differ from the upstream one (rho 1.4, p 1: docs/method.md sec. 4.1).
ParticleSet<2> near_corner() {
  ParticleSet<2> p;
  const int n = 40;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    const double r = 0.002 * (i + 1), phi = 0.37 * i;
    p.x[i] = Vec<2>(0.6 + r * std::cos(phi), 0.2 + r * std::sin(phi));
    p.v[i] = Vec<2>(2.0 + 0.02 * i, 0.3 - 0.01 * i);
    p.rho[i] = 2.0 + 0.05 * i;
    p.p[i] = 3.0 + 0.1 * i;
    p.u[i] = p.p[i] / ((kGamma - 1.0) * p.rho[i]);
    p.cs[i] = std::sqrt(kGamma * p.p[i] / p.rho[i]);
    p.h[i] = 0.02;
    p.m[i] = 1e-4;
    p.id[i] = i;
  }
  return p;
}

double enthalpy(const ParticleSet<2>& p, std::size_t i) {
  return 0.5 * p.v[i].squaredNorm() + kGamma / (kGamma - 1.0) * p.p[i] / p.rho[i];
}

TEST(CornerFix, OffByDefaultAndThenTouchesNothing) {
  CornerFixOptions options;
  EXPECT_FALSE(options.enabled);
  auto p = near_corner();
  const auto before = p;
  const auto report = apply_corner_fix<2>(p, p.size(), Vec<2>(0.6, 0.2), 0.6, kGamma, options);
  EXPECT_EQ(report.reset, 0u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.rho[i], before.rho[i]);
    EXPECT_EQ(p.v[i], before.v[i]);
    EXPECT_EQ(p.u[i], before.u[i]);
  }
}

// Both modes: within radius h of the corner the entropy is the reference one and the total
// enthalpy per particle is unchanged, the velocity keeps its direction and u, cs follow the
// ideal gas; beyond radius h nothing changes.
TEST(CornerFix, SetsTheEntropyAndKeepsTheTotalEnthalpy) {
  const double reference = entropy_function(1.0, 1.4, kGamma);
  for (const CornerFixMode mode : {CornerFixMode::density, CornerFixMode::internal_energy}) {
    CornerFixOptions options{true, 1.5, mode};
    auto p = near_corner();
    const auto before = p;
    const auto report =
        apply_corner_fix<2>(p, p.size(), Vec<2>(0.6, 0.2), reference, kGamma, options);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const bool near = (before.x[i] - Vec<2>(0.6, 0.2)).norm() < 1.5 * 0.02;
      if (!near) {
        EXPECT_EQ(p.rho[i], before.rho[i]);
        EXPECT_EQ(p.p[i], before.p[i]);
        EXPECT_EQ(p.v[i], before.v[i]);
        continue;
      }
      ++expected;
      EXPECT_TRUE(
          close_rel(entropy_function(p.p[i], p.rho[i], kGamma), reference, 1e-14, "entropy set"));
      EXPECT_TRUE(close_rel(enthalpy(p, i), enthalpy(before, i), 1e-14, "total enthalpy kept"));
      EXPECT_TRUE(close_abs(p.v[i].normalized().dot(before.v[i].normalized()), 1.0, 1e-15,
                            "direction kept"));
      EXPECT_TRUE(
          close_rel(p.u[i], p.p[i] / ((kGamma - 1) * p.rho[i]), 1e-15, "u = p/((g-1) rho)"));
      EXPECT_TRUE(close_rel(p.cs[i], std::sqrt(kGamma * p.p[i] / p.rho[i]), 1e-15, "cs"));
      if (mode == CornerFixMode::density) {
        EXPECT_EQ(p.p[i], before.p[i]);
      } else {
        EXPECT_EQ(p.rho[i], before.rho[i]);
      }
      EXPECT_EQ(p.x[i], before.x[i]);
      EXPECT_EQ(p.m[i], before.m[i]);
    }
    EXPECT_GT(expected, 10u);
    EXPECT_LT(expected, p.size());
    EXPECT_EQ(report.reset, expected);
    EXPECT_EQ(report.clamped, 0u);
  }
}

// By hand, W&C form: rho 2, p 1, v (2, 1) reset to the upstream entropy of (rho 1.4, p 1) gives
// rho = 1.4 (p kept), H = 5/2 + 3.5 / 2 = 4.25, |v|^2 / 2 = 4.25 - 3.5 / 1.4 = 1.75.
TEST(CornerFix, HandExampleAndClampedSpeed) {
  ParticleSet<2> p;
  p.resize(2);
  p.x[0] = Vec<2>(0.0, 0.0);
  p.x[1] = Vec<2>(0.001, 0.0);
  p.v[0] = Vec<2>(2.0, 1.0);
  p.v[1] = Vec<2>(1.0, 0.5);  // H = 0.625 + 1.75 = 2.375 < 2.5: cannot keep it
  for (int i = 0; i < 2; ++i) {
    p.rho[i] = 2.0;
    p.p[i] = 1.0;
    p.h[i] = 0.01;
  }
  const auto report = apply_corner_fix<2>(p, 2, Vec<2>(0, 0), entropy_function(1.0, 1.4, kGamma),
                                          kGamma, CornerFixOptions{true, 1.0});
  EXPECT_TRUE(close_rel(p.rho[0], 1.4, 1e-15, "rho reset"));
  const double speed = std::sqrt(3.5);
  EXPECT_TRUE(close_rel(p.v[0][0], speed * 2 / std::sqrt(5.0), 1e-15, "v_x"));
  EXPECT_TRUE(close_rel(p.v[0][1], speed / std::sqrt(5.0), 1e-15, "v_y"));
  EXPECT_EQ(p.v[1], Vec<2>::Zero());
  EXPECT_EQ(report.reset, 2u);
  EXPECT_EQ(report.clamped, 1u);
}

TEST(CornerFix, RejectsBadParameters) {
  auto p = near_corner();
  const CornerFixOptions on{true, 1.5};
  const Vec<2> c(0.6, 0.2);
  EXPECT_THROW(apply_corner_fix<2>(p, p.size(), c, 0.0, kGamma, on), std::invalid_argument);
  EXPECT_THROW(apply_corner_fix<2>(p, p.size(), c, 0.6, 1.0, on), std::invalid_argument);
  EXPECT_THROW(apply_corner_fix<2>(p, p.size(), c, 0.6, kGamma, CornerFixOptions{true, 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
