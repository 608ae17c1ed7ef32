#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/verification/norms/error_norms.hpp>

namespace shockbench::verification {
namespace {

using shockbench::testing::close_rel;

// Errors +1, -2, +3, -4 on a zero exact field: mean |e| = 2.5, rms = sqrt(30/4), max 4.
TEST(ErrorNorms, ParticleMeanOfKnownErrors) {
  const std::vector<double> exact(4, 0.0), value{1, -2, 3, -4};
  const auto n = error_norms(value, exact);
  EXPECT_TRUE(close_rel(n.L1, 2.5, 1e-15, "L1"));
  EXPECT_TRUE(close_rel(n.L2, std::sqrt(7.5), 1e-15, "L2"));
  EXPECT_TRUE(close_rel(n.Linf, 4.0, 1e-15, "Linf"));
  EXPECT_EQ(n.n, 4u);
}

// Volume weights 3, 1, 1, 1 (m/rho): L1 = (3*1 + 2 + 3 + 4) / 6 = 2, L2 = sqrt((3+4+9+16)/6).
TEST(ErrorNorms, VolumeWeightingIsTheIntegralNormNotTheParticleMean) {
  const std::vector<double> exact{5, 5, 5, 5}, value{6, 3, 8, 1};
  const std::vector<double> mass{3, 1, 2, 0.5}, rho{1, 1, 2, 0.5};
  const auto w = volume_weights(mass, rho);
  const auto n = error_norms(value, exact, w);
  EXPECT_TRUE(close_rel(n.L1, 2.0, 1e-15, "L1 volume"));
  EXPECT_TRUE(close_rel(n.L2, std::sqrt(32.0 / 6.0), 1e-15, "L2 volume"));
  EXPECT_TRUE(close_rel(n.Linf, 4.0, 1e-15, "Linf volume"));
}

TEST(ErrorNorms, MaskDropsParticlesAndAnEmptyMaskIsAnError) {
  const std::vector<double> exact(3, 0.0), value{1, 100, 1};
  const std::vector<std::uint8_t> keep{1, 0, 1};
  EXPECT_TRUE(close_rel(error_norms(value, exact, {}, keep).Linf, 1.0, 0.0, "masked Linf"));
  const std::vector<std::uint8_t> none{0, 0, 0};
  EXPECT_THROW(error_norms(value, exact, {}, none), std::invalid_argument);
  EXPECT_THROW(error_norms(value, std::vector<double>(2, 0.0)), std::invalid_argument);
}

TEST(BuildMask, WindowsAroundJumpsOriginAndWallsScaleWithH) {
  const std::vector<double> x{-0.9, -0.05, 0.05, 0.3, 0.52, 0.95};
  const std::vector<double> h(x.size(), 0.02);
  MaskSpec spec;
  spec.jump_window_h = 3;    // |x - 0.5| < 0.06 drops 0.52
  spec.origin_window_h = 3;  // |x| < 0.06 drops -0.05, 0.05
  spec.walls = {1.0};
  spec.wall_window_h = 3;  // |x - 1| < 0.06 drops 0.95
  const auto keep = build_mask(x, h, std::vector<double>{0.5}, spec);
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{1, 0, 0, 1, 0, 0}));
}

TEST(BinProfile, MeansAndSpreadPerBinWithEmptyBinsCounted) {
  const std::vector<double> x{0.1, 0.2, 0.3, 0.9}, q{1, 3, 5, 7};
  const auto p = bin_profile(x, q, 0.0, 1.0, 4);
  ASSERT_EQ(p.count, (std::vector<std::size_t>{2, 1, 0, 1}));
  EXPECT_TRUE(close_rel(p.mean[0], 2.0, 1e-15, "bin 0 mean"));
  EXPECT_TRUE(close_rel(p.stddev[0], 1.0, 1e-15, "bin 0 sd"));
  EXPECT_TRUE(close_rel(p.centre[3], 0.875, 1e-15, "bin 3 centre"));
}

}  // namespace
}  // namespace shockbench::verification
