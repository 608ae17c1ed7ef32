// Properties of every kernel in every dimension: normalisation, second moment, derivatives,
// compact support, smoothness at the piece boundaries, sign and monotonicity.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "kernels/gauss_legendre.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

// 16 points per polynomial piece: exact for degree <= 31; the integrands below have degree
// <= 15 (Wendland C6 in 3D: degree 11 times r^4).
const kernels::GaussLegendre<16> gauss;

// Surface of the unit sphere in d dimensions: 2, 2 pi, 4 pi.
constexpr double unit_surface(int dim) {
  return dim == 1 ? 2.0 : (dim == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi);
}

// Integral of W(r, h) r^power dV over its support, i.e.
//   surface(d) * sum over pieces of the integral of W(r, h) r^(power + d - 1) dr,
// by Gauss-Legendre on each polynomial piece [b_(k-1) h, b_k h].
template <typename K>
double radial_moment(int power, double h) {
  double sum = 0.0, lo = 0.0;
  for (const double b : K::Definition::breakpoints) {
    sum += gauss.integrate([&](double r) { return K::W(r, h) * std::pow(r, power + K::dim - 1); },
                           lo * h, b * h);
    lo = b;
  }
  return unit_surface(K::dim) * sum;
}

// Exact second moments M2 = (integral of r^2 W dV) / h^2
//   = surface(d) sigma_d * integral_0^R q^(d+1) f(q) dq,
// integrated by hand piece by piece (exact rationals; the pi of sigma_d cancels the surface):
//   cubic    1/3,  31/49,       9/10     (1D: variance of M_n is n/12, n = 4)
//   quartic  5/12, 9759/12208,  23/20    (1D: n = 5)
//   quintic  1/2,  2771/2868,   7/5      (1D: n = 6)
//   C2       8/21, 5/9,         4/5
//   C4       4/15, 14/33,       8/13
//   C6       8/39, 12/35,       1/2
// Cross-check with Dehnen & Aly 2012 (MNRAS 425:1068) Table 1, which lists gamma = H/h_DA for
// support H = R h and h_DA = 2 sigma_DA, sigma_DA^2 = M2 h^2 / d, i.e. M2 = d R^2 / (4 gamma^2).
struct MomentRow {
  std::string_view name;
  std::array<double, 3> m2;
  std::array<double, 3> gamma;  // Dehnen & Aly 2012 Table 1 (7 digits); 0 where not quoted
};
constexpr std::array<MomentRow, 6> moments{{
    {"cubic", {1.0 / 3.0, 31.0 / 49.0, 9.0 / 10.0}, {1.732051, 1.778002, 1.825742}},
    {"quartic", {5.0 / 12.0, 9759.0 / 12208.0, 23.0 / 20.0}, {1.936492, 1.977173, 2.018932}},
    {"quintic", {1.0 / 2.0, 2771.0 / 2868.0, 7.0 / 5.0}, {2.121321, 2.158131, 2.195775}},
    {"wendland-c2", {8.0 / 21.0, 5.0 / 9.0, 4.0 / 5.0}, {1.620185, 1.897367, 1.936492}},
    {"wendland-c4", {4.0 / 15.0, 14.0 / 33.0, 8.0 / 13.0}, {1.936492, 2.171239, 2.207940}},
    {"wendland-c6", {8.0 / 39.0, 12.0 / 35.0, 1.0 / 2.0}, {0.0, 2.415230, 2.449490}},
}};

const MomentRow& moment_row(std::string_view name) {
  const auto* row = std::find_if(moments.begin(), moments.end(),
                                 [&](const MomentRow& m) { return m.name == name; });
  if (row == moments.end()) throw std::invalid_argument("no moment row for kernel");
  return *row;
}

template <typename K>
class KernelProperties : public ::testing::Test {};

using AllKernels =
    ::testing::Types<Kernel<CubicSpline, 1>, Kernel<CubicSpline, 2>, Kernel<CubicSpline, 3>,
                     Kernel<QuarticSpline, 1>, Kernel<QuarticSpline, 2>, Kernel<QuarticSpline, 3>,
                     Kernel<QuinticSpline, 1>, Kernel<QuinticSpline, 2>, Kernel<QuinticSpline, 3>,
                     Kernel<WendlandC2, 1>, Kernel<WendlandC2, 2>, Kernel<WendlandC2, 3>,
                     Kernel<WendlandC4, 1>, Kernel<WendlandC4, 2>, Kernel<WendlandC4, 3>,
                     Kernel<WendlandC6, 1>, Kernel<WendlandC6, 2>, Kernel<WendlandC6, 3>>;

struct KernelTestName {
  template <typename K>
  static std::string GetName(int) {
    std::string name(K::Definition::name);
    std::replace(name.begin(), name.end(), '-', '_');  // '-' means "exclude" in gtest filters
    return name + "_" + std::to_string(K::dim) + "D";
  }
};
TYPED_TEST_SUITE(KernelProperties, AllKernels, KernelTestName);

template <typename K>
std::string label(std::string_view what, double q) {
  return std::string(K::Definition::name) + " " + std::to_string(K::dim) + "D " + std::string(what)
         + " at q = " + std::to_string(q);
}

// Largest |df| and |f| on a fine grid: the scale for absolute tolerances.
template <typename K>
double max_abs_df() {
  double m = 0.0;
  for (int i = 0; i <= 4000; ++i) m = std::max(m, std::abs(K::df(K::support * i / 4000.0)));
  return m;
}

TYPED_TEST(KernelProperties, BreakpointsEndAtTheSupport) {
  using K = TypeParam;
  const auto& b = K::Definition::breakpoints;
  EXPECT_EQ(b.back(), K::support);
  EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
  EXPECT_GT(b.front(), 0.0);
}

TYPED_TEST(KernelProperties, IntegratesToOne) {
  using K = TypeParam;
  for (const double h : {1.0, 0.37, 2.9}) {
    EXPECT_TRUE(close_rel(radial_moment<K>(0, h), 1.0, 1e-10,
                          label<K>("integral of W dV, h = " + std::to_string(h), 0.0)));
  }
}

TYPED_TEST(KernelProperties, SecondMomentMatchesClosedForm) {
  using K = TypeParam;
  const double exact = moment_row(K::Definition::name).m2[K::dim - 1];
  for (const double h : {1.0, 0.37}) {
    EXPECT_TRUE(close_rel(radial_moment<K>(2, h), exact * h * h, 1e-10,
                          label<K>("integral of r^2 W dV / h^2, h = " + std::to_string(h), 0.0)));
  }
}

TYPED_TEST(KernelProperties, SecondMomentAgreesWithDehnenAlyTable1) {
  using K = TypeParam;
  const MomentRow& row = moment_row(K::Definition::name);
  const double gamma = row.gamma[K::dim - 1];
  if (gamma == 0.0) GTEST_SKIP() << "Dehnen & Aly gamma not quoted here for this dimension";
  const double from_table = K::dim * K::support * K::support / (4.0 * gamma * gamma);
  // The table has 7 significant digits; 2.171239 (C4, 2D) differs from the exact 2.1712406 by
  // 7e-7, so the bound on M2 (which goes as gamma^-2) is 2e-6.
  EXPECT_TRUE(close_rel(row.m2[K::dim - 1], from_table, 2e-6, label<K>("M2 vs gamma", 0.0)));
}

// Central differences with step 1e-5 h: truncation error ~ 1e-10 relative, round-off ~ 1e-11.
// Points within 1e-3 h of a piece boundary are skipped (the third derivative jumps there).
// Errors are relative to the reference, floored at 1% of the kernel's peak slope so that
// relative errors where the derivative passes through zero or vanishes at the support do not
// count.
TYPED_TEST(KernelProperties, DerivativesMatchFiniteDifferences) {
  using K = TypeParam;
  const double h = 0.8, eps = 1e-5 * h;
  const double slope_scale = K::sigma / (K::h_power(h) * h) * max_abs_df<K>();
  const double dh_scale = slope_scale * K::support * (K::dim + 1);
  for (int i = 1; i < 200; ++i) {
    const double q = K::support * (i + 0.137) / 200.0;
    if (q >= K::support) continue;
    const auto& b = K::Definition::breakpoints;
    if (std::any_of(b.begin(), b.end(), [&](double k) { return std::abs(q - k) < 1e-3; })) {
      continue;
    }
    const double r = q * h;
    const double fd_r = (K::W(r + eps, h) - K::W(r - eps, h)) / (2.0 * eps);
    const double ref_r = K::dWdr(r, h);
    EXPECT_TRUE(close_abs(ref_r, fd_r, 1e-6 * std::max(std::abs(fd_r), 1e-2 * slope_scale),
                          label<K>("dW/dr vs central difference", q)));
    const double fd_h = (K::W(r, h + eps) - K::W(r, h - eps)) / (2.0 * eps);
    const double ref_h = K::dWdh(r, h);
    EXPECT_TRUE(close_abs(ref_h, fd_h, 1e-6 * std::max(std::abs(fd_h), 1e-2 * dh_scale),
                          label<K>("dW/dh vs central difference", q)));
  }
}

TYPED_TEST(KernelProperties, FusedEvaluationMatchesSeparateCalls) {
  using K = TypeParam;
  const double h = 1.7;
  for (int i = 0; i <= 100; ++i) {
    const double r = K::support * h * i / 100.0;
    const KernelSample s = K::W_and_dWdr(r, 1.0 / h);
    const double w = K::W(r, h), dw = K::dWdr(r, h);
    EXPECT_TRUE(close_abs(s.w, w, 1e-14 * K::W(0.0, h), label<K>("fused W", r / h)));
    EXPECT_TRUE(close_abs(s.dwdr, dw, 1e-14 * K::sigma / K::h_power(h) / h * max_abs_df<K>(),
                          label<K>("fused dW/dr", r / h)));
  }
}

TYPED_TEST(KernelProperties, VanishesAtAndBeyondTheSupport) {
  using K = TypeParam;
  const double h = 0.6;
  for (const double q : {K::support, std::nextafter(K::support, 1e9), 1.01 * K::support,
                         2.0 * K::support, 10.0 * K::support, 1e6}) {
    const double r = q * h;
    EXPECT_EQ(K::W(r, h), 0.0) << label<K>("W", q);
    EXPECT_EQ(K::dWdr(r, h), 0.0) << label<K>("dW/dr", q);
    EXPECT_EQ(K::dWdh(r, h), 0.0) << label<K>("dW/dh", q);
    const KernelSample s = K::W_and_dWdr(r, 1.0 / h);
    EXPECT_EQ(s.w, 0.0) << label<K>("fused W", q);
    EXPECT_EQ(s.dwdr, 0.0) << label<K>("fused dW/dr", q);
  }
}

// f, f' and f'' are continuous at every piece boundary and at the support (all six kernels are
// at least C2): one-sided limits from 1e-9 (f, f') and from difference quotients with step 1e-6
// (f'') agree to a small fraction of f(0).
TYPED_TEST(KernelProperties, SmoothAtPieceBoundaries) {
  using K = TypeParam;
  const double scale = K::f(0.0);
  for (const double k : K::Definition::breakpoints) {
    const double d = 1e-9;
    EXPECT_TRUE(close_abs(K::f(k + d), K::f(k - d), 1e-7 * scale, label<K>("f jump", k)));
    EXPECT_TRUE(close_abs(K::df(k + d), K::df(k - d), 1e-7 * scale, label<K>("f' jump", k)));
    const double s = 1e-6;
    const double right = (K::df(k + 2.0 * s) - K::df(k + s)) / s;
    const double left = (K::df(k - s) - K::df(k - 2.0 * s)) / s;
    EXPECT_TRUE(close_abs(right, left, 1e-4 * scale, label<K>("f'' jump", k)));
  }
  EXPECT_TRUE(close_abs(K::f(K::support), 0.0, 0.0, label<K>("f at support", K::support)));
  EXPECT_TRUE(close_abs(K::df(K::support), 0.0, 0.0, label<K>("f' at support", K::support)));
}

TYPED_TEST(KernelProperties, PositiveAndDecreasingInside) {
  using K = TypeParam;
  const double h = 1.3;
  EXPECT_GT(K::W(0.0, h), 0.0);
  EXPECT_EQ(K::dWdr(0.0, h), 0.0) << label<K>("dW/dr", 0.0);  // smooth at the origin
  for (int i = 1; i < 5000; ++i) {
    const double q = K::support * i / 5000.0;
    EXPECT_GT(K::W(q * h, h), 0.0) << label<K>("W", q);
    EXPECT_LT(K::dWdr(q * h, h), 0.0) << label<K>("dW/dr", q);
  }
}

}  // namespace
}  // namespace shockbench::solver
