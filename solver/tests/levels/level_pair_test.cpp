// The symmetric pair kernels of a level jump: the same from both sides, equal to W within a
// level, and each equal to its definition.

#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_pair.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_rel;

template <int Dim>
void check_pair_kernels() {
  using K = Kernel<CubicSpline, Dim>;
  const double hi = 0.2;
  const double hj = 0.1;
  for (const double r : {0.0, 0.05, 0.15, 0.25, 0.28}) {  // all inside 2 (h_i + h_j)/2
    for (const auto s : {PairSmoothing::mean_h, PairSmoothing::kernel_average}) {
      const auto ij = pair_kernel<K>(s, r, hi, hj);
      const auto ji = pair_kernel<K>(s, r, hj, hi);
      EXPECT_EQ(ij.w, ji.w);
      EXPECT_EQ(ij.dwdr, ji.dwdr);
      const auto same = pair_kernel<K>(s, r, hi, hi);
      EXPECT_TRUE(close_rel(same.w, K::W(r, hi), 1e-14, "within a level: W(h)"));
    }
    const auto mean = pair_kernel<K>(PairSmoothing::mean_h, r, hi, hj);
    EXPECT_TRUE(close_rel(mean.w, K::W(r, 0.15), 1e-14, "W(r, (h_i + h_j)/2)"));
    const auto avg = pair_kernel<K>(PairSmoothing::kernel_average, r, hi, hj);
    EXPECT_TRUE(close_rel(avg.w, 0.5 * (K::W(r, hi) + K::W(r, hj)), 1e-14, "kernel average"));
    if (r > 0.0) {
      EXPECT_TRUE(close_rel(avg.dwdr, 0.5 * (K::dWdr(r, hi) + K::dWdr(r, hj)), 1e-14,
                            "kernel average gradient"));
    }
  }
  EXPECT_EQ((pair_search_radius<K>(hi, hj)), 2.0 * hi);
}

TEST(LevelPair, SymmetricAndReducingToWWithinALevel) {
  check_pair_kernels<1>();
  check_pair_kernels<2>();
  check_pair_kernels<3>();
  EXPECT_EQ(parse_pair_smoothing("kernel_average"), PairSmoothing::kernel_average);
  EXPECT_THROW(parse_pair_smoothing("geometric"), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
