#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "support/worst_error.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

// Checks of the defining properties against the parameters only (never against the code's own
// numbers): equal masses, side mass = rho * side volume, exact lattice densities, internal
// energies p / ((gamma - 1) rho), the jump halfway between rows at the diaphragm.
template <int Dim>
void expect_sod_properties(const SodParams& q) {
  const auto ic = sod_shock_tube<Dim>(q);
  const auto& p = ic.particles;
  p.check_consistent();
  const auto& box = ic.boundary.box;
  ASSERT_GT(p.size(), 0u);

  double transverse_volume = 1.0;
  for (int k = 1; k < Dim; ++k) transverse_volume *= box.hi[k] - box.lo[k];
  const double volume_left = (q.x_diaphragm - q.x_min) * transverse_volume;
  const double volume_right = (box.hi[0] - q.x_diaphragm) * transverse_volume;

  double mass_left = 0, mass_right = 0;
  std::size_t n_left = 0, n_right = 0;
  double max_left_x = -std::numeric_limits<double>::infinity();
  double min_right_x = std::numeric_limits<double>::infinity();
  std::array<test::WorstRelativeError, 5> worst{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.m[i], p.m[0]) << "unequal mass at particle " << i;
    ASSERT_EQ(p.id[i], static_cast<std::int64_t>(i));
    ASSERT_EQ(p.level[i], 0);
    const bool left = p.x[i][0] < q.x_diaphragm;
    const double rho = left ? q.rho_left : q.rho_right;
    const double pressure = left ? q.p_left : q.p_right;
    worst[0].add(p.rho[i], rho, i);                                      // particle density
    worst[1].add(p.u[i], pressure / ((q.gamma - 1) * rho), i);           // internal energy
    worst[2].add(p.p[i], pressure, i);                                   // pressure
    worst[3].add(p.cs[i], std::sqrt(q.gamma * pressure / rho), i);       // sound speed
    worst[4].add(p.h[i], q.eta * std::pow(p.m[i] / rho, 1.0 / Dim), i);  // h
    ASSERT_EQ(p.alpha[i], q.alpha);
    ASSERT_EQ(p.v[i][0], left ? q.v_left : q.v_right);
    for (int k = 0; k < Dim; ++k) {
      ASSERT_GT(p.x[i][k], box.lo[k]);
      ASSERT_LT(p.x[i][k], box.hi[k]);
    }
    if (left) {
      mass_left += p.m[i];
      ++n_left;
      max_left_x = std::max(max_left_x, p.x[i][0]);
    } else {
      mass_right += p.m[i];
      ++n_right;
      min_right_x = std::min(min_right_x, p.x[i][0]);
    }
  }
  EXPECT_TRUE(close_rel(worst[0].value, worst[0].reference, 1e-12, "particle density"))
      << "particle " << worst[0].index;
  EXPECT_TRUE(close_rel(worst[1].value, worst[1].reference, 1e-12, "internal energy"))
      << "particle " << worst[1].index;
  EXPECT_TRUE(close_rel(worst[2].value, worst[2].reference, 1e-12, "pressure"))
      << "particle " << worst[2].index;
  EXPECT_TRUE(close_rel(worst[3].value, worst[3].reference, 1e-12, "sound speed"))
      << "particle " << worst[3].index;
  EXPECT_TRUE(close_rel(worst[4].value, worst[4].reference, 1e-12, "h"))
      << "particle " << worst[4].index;
  EXPECT_TRUE(close_rel(mass_left, q.rho_left * volume_left, 1e-12, "left mass"));
  EXPECT_TRUE(close_rel(mass_right, q.rho_right * volume_right, 1e-12, "right mass"));
  EXPECT_TRUE(close_rel(double(n_left) * p.m[0] / volume_left, q.rho_left, 1e-12, "mean rho L"));
  EXPECT_TRUE(close_rel(double(n_right) * p.m[0] / volume_right, q.rho_right, 1e-12, "mean rho R"));

  // The jump: the last left and first right rows sit half their own spacing from the diaphragm.
  ASSERT_EQ(ic.lattices.size(), 2u);
  const double dx_left = ic.lattices[0].row_spacing[0];
  const double dx_right = ic.lattices[1].row_spacing[0];
  EXPECT_TRUE(close_abs(max_left_x, q.x_diaphragm - dx_left / 2, 1e-14, "last left row"));
  EXPECT_TRUE(close_abs(min_right_x, q.x_diaphragm + dx_right / 2, 1e-14, "first right row"));
  // Extent: exact on the left, the right end within half a step of right rows of x_max.
  EXPECT_EQ(box.lo[0], q.x_min);
  const double rows_per_step = uses_parity(q.lattice, Dim) ? 2.0 : 1.0;
  EXPECT_LE(std::abs(box.hi[0] - q.x_max), 0.5 * rows_per_step * dx_right + 1e-14);
  EXPECT_FALSE(box.periodic[0]);
  EXPECT_EQ(ic.boundary.faces[0][0], q.x_faces);
  for (int k = 1; k < Dim; ++k) {
    EXPECT_TRUE(box.periodic[k]);
    EXPECT_EQ(box.lo[k], -box.hi[k]);
    // Both lattices tile the periodic width with whole rows.
    for (const auto& g : ic.lattices) {
      EXPECT_TRUE(close_rel(double(g.rows[k]) * g.row_spacing[k], box.hi[k] - box.lo[k], 1e-14,
                            "whole rows across the width"));
    }
  }
}

TEST(SodShockTube, DefiningProperties1D) {
  expect_sod_properties<1>(SodParams{.resolution = 64});
}
TEST(SodShockTube, DefiningProperties1DRoundedRightEnd) {
  expect_sod_properties<1>(SodParams{.resolution = 100});  // 6.25 right particles: rounded
}
TEST(SodShockTube, DefiningProperties2D) {
  expect_sod_properties<2>(SodParams{.resolution = 40, .transverse_rows = 6});
}
TEST(SodShockTube, DefiningProperties3D) {
  expect_sod_properties<3>(SodParams{.resolution = 24, .transverse_rows = 3});
}
TEST(SodShockTube, DefiningPropertiesClosePacked2DAnd3D) {
  expect_sod_properties<2>(
      SodParams{.resolution = 40, .transverse_rows = 6, .lattice = LatticeType::close_packed});
  expect_sod_properties<3>(
      SodParams{.resolution = 20, .transverse_rows = 4, .lattice = LatticeType::close_packed});
}
TEST(SodShockTube, DefiningPropertiesBodyCentred2DAnd3D) {
  expect_sod_properties<2>(
      SodParams{.resolution = 40, .transverse_rows = 6, .lattice = LatticeType::body_centred});
  expect_sod_properties<3>(
      SodParams{.resolution = 20, .transverse_rows = 4, .lattice = LatticeType::body_centred});
}
TEST(SodShockTube, DefiningPropertiesOtherStatesAndOpenEnds) {
  // Monaghan-Gingold style 4:1 density ratio, moving gas, open ends (docs/method.md sec. 4.4).
  expect_sod_properties<2>(SodParams{.resolution = 30,
                                     .rho_right = 0.25,
                                     .p_right = 0.1795,
                                     .v_right = -0.3,
                                     .gamma = 5.0 / 3.0,
                                     .transverse_rows = 4,
                                     .x_faces = FaceKind::open,
                                     .alpha = 0.1});
}

TEST(SodShockTube, ThreeDimensionalRatioEightIsExactlyTwoToOne) {
  const auto ic = sod_shock_tube<3>(SodParams{.resolution = 32, .transverse_rows = 4});
  const auto& left = ic.lattices[0];
  const auto& right = ic.lattices[1];
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(close_rel(left.row_spacing[k], 1.0 / 32, 1e-13, "left spacing"));
    EXPECT_TRUE(close_rel(right.row_spacing[k], 2.0 / 32, 1e-13, "right spacing"));
  }
  EXPECT_TRUE(close_abs(ic.boundary.box.hi[0], 0.5, 1e-14, "right end"));
  EXPECT_TRUE(close_abs(ic.boundary.box.hi[1], 4 * 2.0 / 32 / 2, 1e-14, "half width"));
  EXPECT_EQ(left.count, 16u * 8 * 8);
  EXPECT_EQ(right.count, 8u * 4 * 4);
}

TEST(SodShockTube, TwoDimensionalRightLatticeIsNearlyIsotropic) {
  const auto ic = sod_shock_tube<2>(SodParams{.resolution = 100, .transverse_rows = 8});
  const auto& right = ic.lattices[1];
  EXPECT_TRUE(close_rel(right.row_spacing[0], right.row_spacing[1], 0.05, "right aspect"));
  EXPECT_TRUE(close_rel(right.mean_spacing(), std::sqrt(8.0) / 100, 0.01, "right mean spacing"));
}

TEST(SodShockTube, SmoothedJumpBlendsMonotonicallyAndKeepsFarStates) {
  SodParams q{.resolution = 200, .smoothing_width = 0.005};
  const auto ic = sod_shock_tube<1>(q);
  const auto& p = ic.particles;
  for (std::size_t i = 1; i < p.size(); ++i) {
    // u(x) = p(x) / ((gamma - 1) rho(x)) falls monotonically from 2.5 to 2 for Sod's states.
    ASSERT_LE(p.u[i], p.u[i - 1] * (1 + 1e-14)) << "u not monotone at particle " << i;
  }
  EXPECT_TRUE(close_rel(p.u.front(), 1.0 / (0.4 * 1.0), 1e-12, "far left u"));
  EXPECT_TRUE(close_rel(p.u.back(), 0.1 / (0.4 * 0.125), 1e-12, "far right u"));
  // One particle either side of the diaphragm is neither state.
  const std::size_t last_left = 99;  // 0.5 * 200 left particles
  ASSERT_LT(p.x[last_left][0], 0.0);
  ASSERT_GT(p.x[last_left + 1][0], 0.0);
  EXPECT_LT(p.u[last_left], 2.5 * (1 - 1e-3));
  EXPECT_GT(p.u[last_left + 1], 2.0 * (1 + 1e-3));
}

TEST(SodShockTube, RejectsBadParametersNamingThem) {
  const auto message = [](SodParams q) {
    try {
      sod_shock_tube<2>(q);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message({.resolution = -1}).find("SodParams.resolution"), std::string::npos);
  EXPECT_NE(message({.x_diaphragm = 0.7}).find("SodParams.x_max"), std::string::npos);
  EXPECT_NE(message({.rho_right = 0}).find("SodParams.rho_right"), std::string::npos);
  EXPECT_NE(message({.gamma = 1}).find("SodParams.gamma"), std::string::npos);
  EXPECT_NE(message({.transverse_rows = 3, .lattice = LatticeType::close_packed})
                .find("SodParams.transverse_rows"),
            std::string::npos);
  EXPECT_NE(message({.x_faces = FaceKind::periodic}).find("SodParams.x_faces"), std::string::npos);
}

}  // namespace
}  // namespace shockbench::solver
