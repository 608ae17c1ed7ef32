// The 1D curvilinear kernels (docs/method.md sec. 10) of every kernel in spherical and
// cylindrical geometry: normalisation from r/h = 0.01 to 10, symmetry, derivatives against
// finite differences, the tables against direct quadrature and the spherical M4 closed form, and
// the planar limit at large radius. The references are this file's own quadrature, written in
// the pair's variables (r_i, r_j, the angle), not the library's (u, v).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "kernels/gauss_legendre.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/kernels/curvilinear_kernel.hpp>
#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

constexpr double pi = std::numbers::pi;
const kernels::GaussLegendre<16> gauss;

// A smoothing length that is not 1, so a wrong power of h shows.
constexpr double h = 0.37;

// Integral of g over [a, b], split at the points in `cuts` that lie inside, each piece on equal
// panels no wider than `width`.
template <typename G>
double integrate(G&& g, double a, double b, std::vector<double> cuts, double width = INFINITY) {
  cuts.push_back(a);
  cuts.push_back(b);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double lo = std::max(a, cuts[k]), hi = std::min(b, cuts[k + 1]);
    if (hi <= lo) continue;
    const int panels = std::isfinite(width) ? static_cast<int>(std::ceil((hi - lo) / width)) : 1;
    for (int p = 0; p < panels; ++p) {
      sum += gauss.integrate(g, lo + (hi - lo) * p / panels, lo + (hi - lo) * (p + 1) / panels);
    }
  }
  return sum;
}

template <typename Def>
std::vector<double> breakpoints_times(double scale) {
  std::vector<double> b;
  for (const double x : Def::breakpoints) b.push_back(x * scale);
  return b;
}

struct Reference {
  double w, dw_dri, dw_drj;
};

// Spherical: W = 2 pi / (r_i r_j) integral from |r_i - r_j| to r_i + r_j of W_3D(d) d dd, the
// shell average of the 3D kernel times 4 pi; derivatives by the Leibniz rule.
template <typename Def>
Reference spherical_reference(double ri, double rj) {
  using K = Kernel<Def, 3>;
  const double lo = std::abs(ri - rj), top = ri + rj, reach = K::support * h;
  if (lo >= reach) return {0.0, 0.0, 0.0};
  const double integral = integrate([](double d) { return K::W(d, h) * d; }, lo,
                                    std::min(top, reach), breakpoints_times<Def>(h));
  const double w = 2.0 * pi * integral / (ri * rj);
  const double upper = top < reach ? top * K::W(top, h) : 0.0, lower = lo * K::W(lo, h);
  const double sign = ri > rj ? 1.0 : (ri < rj ? -1.0 : 0.0);
  return {w, -w / ri + 2.0 * pi * (upper - sign * lower) / (ri * rj),
          -w / rj + 2.0 * pi * (upper + sign * lower) / (ri * rj)};
}

// Cylindrical: W = integral over phi in [0, 2 pi] of W_2D(Q), Q^2 = (r_i - r_j)^2
// + 4 r_i r_j sin^2(phi/2), split where Q crosses a breakpoint; the piece at phi = 0 on panels
// halving 40 times toward it (Q is near-singular there when r_i ~ r_j).
template <typename Def>
Reference cylindrical_reference(double ri, double rj) {
  using K = Kernel<Def, 2>;
  const double x2 = (ri - rj) * (ri - rj), p = 4.0 * ri * rj;
  std::vector<double> cuts{0.0, pi};
  for (const double b : Def::breakpoints) {
    const double s2 = (b * b * h * h - x2) / p;
    if (p > 0.0 && s2 > 0.0 && s2 < 1.0) cuts.push_back(2.0 * std::asin(std::sqrt(s2)));
  }
  std::sort(cuts.begin(), cuts.end());
  const auto value = [&](double phi, int which) {
    const double s2 = std::sin(0.5 * phi) * std::sin(0.5 * phi);
    const double q = std::sqrt(x2 + p * s2);
    if (which == 0) return K::W(q, h);
    if (q == 0.0) return 0.0;
    const double dq = which == 1 ? (ri - rj + 2.0 * rj * s2) / q : (rj - ri + 2.0 * ri * s2) / q;
    return K::dWdr(q, h) * dq;
  };
  Reference r{0.0, 0.0, 0.0};
  double* out[3] = {&r.w, &r.dw_dri, &r.dw_drj};
  for (int which = 0; which < 3; ++which) {
    const auto g = [&](double phi) { return value(phi, which); };
    double sum = 0.0;
    const double first = cuts[1];
    double edge = first;
    for (int k = 0; k < 40; ++k) {
      sum += gauss.integrate(g, 0.5 * edge, edge);
      edge *= 0.5;
    }
    sum += gauss.integrate(g, 0.0, edge);
    for (std::size_t k = 1; k + 1 < cuts.size(); ++k) {
      sum += integrate(g, cuts[k], cuts[k + 1], {}, 0.25 * (cuts[k + 1] - cuts[k]));
    }
    *out[which] = 2.0 * sum;
  }
  return r;
}

template <typename Def, int Dim>
Reference reference(double ri, double rj) {
  if constexpr (Dim == 3) {
    return spherical_reference<Def>(ri, rj);
  } else {
    return cylindrical_reference<Def>(ri, rj);
  }
}

// The radii of the pairs checked: r_i / h from 0.01 to 50, r_j = r_i + x h with x across the
// support on a step that avoids the table's nodes.
std::vector<double> radii_over_h() {
  return {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.3, 1.7, 2.0, 2.6, 3.0, 5.0, 10.0, 50.0};
}
template <typename K, typename Visit>
void for_pairs(int steps, Visit&& visit) {
  for (const double eta : radii_over_h()) {
    const double ri = eta * h;
    for (int k = 0; k <= steps; ++k) {
      const double rj = ri + K::support * h * (2.0 * k / steps - 1.0) * 0.999;
      if (rj > 0.0) visit(ri, rj);
    }
  }
}

// Worst error of a set of comparisons, each as |value - reference| / scale.
struct Worst {
  double error = 0.0;
  double ri = 0.0, rj = 0.0;
  void add(double value, double ref, double scale, double a, double b) {
    const double e = std::abs(value - ref) / scale;
    if (e > error || !std::isfinite(e)) {
      error = std::isfinite(e) ? e : INFINITY;
      ri = a;
      rj = b;
    }
  }
  std::string where() const {
    return "at r_i/h " + std::to_string(ri / h) + ", r_j/h " + std::to_string(rj / h);
  }
};

template <typename K>
std::string label() {
  return std::string(K::Definition::name) + (K::cartesian_dim == 3 ? " spherical" : " cylindrical");
}

template <typename K>
class CurvilinearKernelProperties : public ::testing::Test {};

using AllCurvilinear =
    ::testing::Types<CurvilinearKernel<CubicSpline, 3>, CurvilinearKernel<QuarticSpline, 3>,
                     CurvilinearKernel<QuinticSpline, 3>, CurvilinearKernel<WendlandC2, 3>,
                     CurvilinearKernel<WendlandC4, 3>, CurvilinearKernel<WendlandC6, 3>,
                     TabulatedCurvilinearKernel<CubicSpline, 3>, CurvilinearKernel<CubicSpline, 2>,
                     CurvilinearKernel<QuarticSpline, 2>, CurvilinearKernel<QuinticSpline, 2>,
                     CurvilinearKernel<WendlandC2, 2>, CurvilinearKernel<WendlandC4, 2>,
                     CurvilinearKernel<WendlandC6, 2>>;
TYPED_TEST_SUITE(CurvilinearKernelProperties, AllCurvilinear);

// The integral of W(r', r, h) r'^(d-1) dr' is 1 at every r: W is the shell (ring) average of a
// normalised kernel times the shell's (ring's) measure. Panels of h/128, split where the
// kernel's pieces join, integrate the interpolant to far below the tolerance.
TYPED_TEST(CurvilinearKernelProperties, NormalisedFromNearTheOriginToTenSmoothingLengths) {
  const TypeParam kernel;
  constexpr int d = TypeParam::cartesian_dim;
  const double reach = TypeParam::support * h;
  double worst = 0.0, worst_eta = 0.0;
  for (const double eta : {0.01, 0.03, 0.1, 0.3, 0.7, 1.0, 1.3, 2.0, 2.7, 4.0, 6.5, 10.0}) {
    const double r = eta * h;
    std::vector<double> cuts;
    for (const double b : TypeParam::Definition::breakpoints) {
      for (const double c : {r - b * h, r + b * h, b * h - r}) cuts.push_back(c);
    }
    const double lo = std::max(0.0, r - reach), hi = r + reach;
    const double integral =
        integrate([&](double rp) { return kernel.W(rp, r, h) * std::pow(rp, d - 1); }, lo, hi, cuts,
                  h / 128.0);
    EXPECT_TRUE(
        close_abs(integral, 1.0, 1e-6, label<TypeParam>() + " at r/h " + std::to_string(eta)));
    if (std::abs(integral - 1.0) > worst) {
      worst = std::abs(integral - 1.0);
      worst_eta = eta;
    }
  }
  std::printf("normalisation %s: max |integral - 1| = %.2e (r/h = %g)\n",
              label<TypeParam>().c_str(), worst, worst_eta);
}

TYPED_TEST(CurvilinearKernelProperties, SymmetricInTheTwoRadii) {
  const TypeParam kernel;
  for_pairs<TypeParam>(41, [&](double ri, double rj) {
    const CurvilinearSample a = kernel.sample(ri, rj, h), b = kernel.sample(rj, ri, h);
    EXPECT_DOUBLE_EQ(a.w, b.w) << ri / h << " " << rj / h;
    EXPECT_DOUBLE_EQ(a.dw_dri, b.dw_drj) << ri / h << " " << rj / h;
    EXPECT_DOUBLE_EQ(a.dw_dh, b.dw_dh) << ri / h << " " << rj / h;
  });
}

// Central differences of step 1e-5 h: their truncation error (the interpolant's third derivative
// and its C1 joins) and round-off are near 1e-8 of W(r, r)/h; the tolerance is 1e-6 of it.
TYPED_TEST(CurvilinearKernelProperties, DerivativesMatchCentralDifferences) {
  const TypeParam kernel;
  const double step = 1e-5 * h;
  Worst di, dj, dh;
  for_pairs<TypeParam>(97, [&](double ri, double rj) {
    const CurvilinearSample s = kernel.sample(ri, rj, h);
    const double scale = kernel.W(ri, ri, h) / h;
    di.add(s.dw_dri, (kernel.W(ri + step, rj, h) - kernel.W(ri - step, rj, h)) / (2.0 * step),
           scale, ri, rj);
    dj.add(s.dw_drj, (kernel.W(ri, rj + step, h) - kernel.W(ri, rj - step, h)) / (2.0 * step),
           scale, ri, rj);
    dh.add(s.dw_dh, (kernel.W(ri, rj, h + step) - kernel.W(ri, rj, h - step)) / (2.0 * step), scale,
           ri, rj);
  });
  std::printf("finite differences %s: dW/dr_i %.1e, dW/dr_j %.1e, dW/dh %.1e of W(r,r)/h\n",
              label<TypeParam>().c_str(), di.error, dj.error, dh.error);
  EXPECT_LE(di.error, 1e-6) << "dW/dr_i " << di.where();
  EXPECT_LE(dj.error, 1e-6) << "dW/dr_j " << dj.where();
  EXPECT_LE(dh.error, 1e-6) << "dW/dh " << dh.where();
}

// Errors of W and its derivatives against a reference, in units of the pair's self value
// W(r_i, r_i) (W(r_i, r_i)/h for the derivatives), over all pairs and over those with both
// radii >= 0.05 h. The tables' largest errors sit where one particle is within a few cells
// (h/128) of the origin and the other near a breakpoint radius: there, at (u, v) = (b, b),
// K is only C2 and its third derivatives are unbounded (docs/method.md sec. 10).
struct Errors {
  Worst w, relative, di, dj, dh;
  Worst w_off, di_off, dj_off, dh_off;  // both radii >= 0.05 h
  void add(const CurvilinearSample& s, const CurvilinearSample& ref, double self, double ri,
           double rj) {
    const bool off_axis = std::min(ri, rj) >= 0.05 * h;
    w.add(s.w, ref.w, self, ri, rj);
    di.add(s.dw_dri, ref.dw_dri, self / h, ri, rj);
    dj.add(s.dw_drj, ref.dw_drj, self / h, ri, rj);
    dh.add(s.dw_dh, ref.dw_dh, self / h, ri, rj);
    if (ref.w > 1e-2 * self) relative.add(s.w, ref.w, ref.w, ri, rj);
    if (!off_axis) return;
    w_off.add(s.w, ref.w, self, ri, rj);
    di_off.add(s.dw_dri, ref.dw_dri, self / h, ri, rj);
    dj_off.add(s.dw_drj, ref.dw_drj, self / h, ri, rj);
    dh_off.add(s.dw_dh, ref.dw_dh, self / h, ri, rj);
  }
  void print(const std::string& what, bool with_dh) const {
    std::printf(
        "%s: W %.1e (%.1e off the axis) of W(r,r), %.1e relative where W > W(r,r)/100; "
        "dW/dr_i %.1e (%.1e), dW/dr_j %.1e (%.1e)",
        what.c_str(), w.error, w_off.error, relative.error, di.error, di_off.error, dj.error,
        dj_off.error);
    if (with_dh) std::printf(", dW/dh %.1e (%.1e)", dh.error, dh_off.error);
    std::printf(" of W(r,r)/h\n");
  }
};

// The kernel against direct quadrature of the Cartesian kernel over the shell (ring). The
// bounds are 2 to 3 times the measured worst (docs/method.md sec. 10): W to 1e-8 of W(r, r),
// the radial derivatives to 1e-6 of W(r, r)/h off the axis (dW/dh 3e-6) and 1e-5 next to it.
TYPED_TEST(CurvilinearKernelProperties, MatchesDirectQuadrature) {
  const TypeParam kernel;
  constexpr int d = TypeParam::cartesian_dim;
  Errors e;
  for_pairs<TypeParam>(97, [&](double ri, double rj) {
    const Reference ref = reference<typename TypeParam::Definition, d>(ri, rj);
    const double self = reference<typename TypeParam::Definition, d>(ri, ri).w;
    // W = h^-d Phi(r_i / h, r_j / h), so h dW/dh = -(d W + r_i dW/dr_i + r_j dW/dr_j).
    const double dw_dh = -(d * ref.w + ri * ref.dw_dri + rj * ref.dw_drj) / h;
    e.add(kernel.sample(ri, rj, h), {ref.w, ref.dw_dri, ref.dw_drj, dw_dh}, self, ri, rj);
  });
  e.print("quadrature " + label<TypeParam>(), true);
  EXPECT_LE(e.w.error, 1e-8) << "W " << e.w.where();
  EXPECT_LE(e.relative.error, 5e-8) << "W " << e.relative.where();
  EXPECT_LE(e.di_off.error, 1e-6) << "dW/dr_i " << e.di_off.where();
  EXPECT_LE(e.dj_off.error, 1e-6) << "dW/dr_j " << e.dj_off.where();
  EXPECT_LE(e.di.error, 1e-5) << "dW/dr_i " << e.di.where();
  EXPECT_LE(e.dj.error, 1e-5) << "dW/dr_j " << e.dj.where();
  EXPECT_LE(e.dh_off.error, 3e-6) << "dW/dh " << e.dh_off.where();
  EXPECT_LE(e.dh.error, 1e-5) << "dW/dh " << e.dh.where();
}

// The closed form's G is 2 integral_0^q s f(s) ds of the 3D-normalised M4 (2 pi sigma_3 = 2):
// G(1) = 0.55, G(2) = 0.7, and every value between matches quadrature; then the whole kernel
// matches the direct quadrature of the 3D kernel over the shell to round-off.
TEST(SphericalCubicSpline, ClosedFormMatchesQuadratureOfTheThreeDimensionalKernel) {
  using K3 = Kernel<CubicSpline, 3>;
  constexpr SphericalCubicSplineKernel kernel;
  EXPECT_TRUE(close_abs(kernel.G(1.0), 0.55, 1e-15, "G(1)"));
  EXPECT_TRUE(close_abs(kernel.G(2.0), 0.7, 1e-15, "G(2)"));
  EXPECT_TRUE(close_abs(kernel.G(3.0), 0.7, 0.0, "G(3)"));
  for (double q = 0.05; q < 2.5; q += 0.05) {
    const double g =
        2.0 * pi * K3::sigma
        * integrate([](double s) { return s * K3::f(s); }, 0.0, std::min(q, 2.0), {1.0});
    EXPECT_TRUE(close_abs(kernel.G(q), g, 1e-15, "G(" + std::to_string(q) + ")"));
    EXPECT_TRUE(close_abs(kernel.dG(q), 2.0 * q * K3::f(q), 1e-14, "G'"));
  }
  Worst w, di, dj;
  for_pairs<SphericalCubicSplineKernel>(97, [&](double ri, double rj) {
    const CurvilinearSample s = kernel.sample(ri, rj, h);
    const Reference ref = spherical_reference<CubicSpline>(ri, rj);
    const double self = spherical_reference<CubicSpline>(ri, ri).w;
    w.add(s.w, ref.w, self, ri, rj);
    di.add(s.dw_dri, ref.dw_dri, self / h, ri, rj);
    dj.add(s.dw_drj, ref.dw_drj, self / h, ri, rj);
  });
  // Both sides lose about log10(r_i / r_j) digits to cancellation when one radius is small.
  EXPECT_LE(w.error, 1e-12) << w.where();
  EXPECT_LE(di.error, 1e-9) << di.where();
  EXPECT_LE(dj.error, 1e-9) << dj.where();
}

// The table built for the M4 in spherical geometry, read against the closed form on a finer
// sampling than MatchesDirectQuadrature's.
TEST(SphericalCubicSpline, TableMatchesClosedForm) {
  constexpr SphericalCubicSplineKernel closed;
  const TabulatedCurvilinearKernel<CubicSpline, 3> table;
  Errors e;
  for_pairs<SphericalCubicSplineKernel>(397, [&](double ri, double rj) {
    e.add(table.sample(ri, rj, h), closed.sample(ri, rj, h), closed.W(ri, ri, h), ri, rj);
  });
  e.print("M4 spherical table against the closed form", true);
  EXPECT_LE(e.w.error, 5e-8) << e.w.where();
  EXPECT_LE(e.relative.error, 1e-7) << e.relative.where();
  EXPECT_LE(e.w_off.error, 5e-9) << e.w_off.where();
  EXPECT_LE(e.di_off.error, 1e-6) << e.di_off.where();
  EXPECT_LE(e.dj_off.error, 1e-6) << e.dj_off.where();
  EXPECT_LE(e.dh_off.error, 2e-6) << e.dh_off.where();
  EXPECT_LE(e.di.error, 3e-5) << e.di.where();
  EXPECT_LE(e.dj.error, 3e-5) << e.dj.where();
  EXPECT_LE(e.dh.error, 5e-5) << e.dh.where();
}

// Far from the origin a shell looks like a slab, but the slab kernel is the 3D kernel integrated
// over the plane normal to r, P_3(x) = integral 2 pi rho W_3D(sqrt(x^2 + rho^2)) drho, not the
// 1D kernel: r_i r_j W = 2 pi integral_|x|^(r_i + r_j) W_3D(d) d dd is exactly P_3(x) once
// r_i + r_j reaches the support. (Masses per steradian: no 4 pi.) For the M4, P_3(0) = 0.7/h
// while the 1D M4 has W(0) = 2/(3h).
template <typename Def>
double slab_kernel(double x) {
  using K = Kernel<Def, 3>;
  std::vector<double> cuts;
  for (const double b : Def::breakpoints) {
    if (b * h > x) cuts.push_back(std::sqrt(b * b * h * h - x * x));
  }
  return integrate(
      [&](double rho) { return 2.0 * pi * rho * K::W(std::sqrt(x * x + rho * rho), h); }, 0.0,
      cuts.back(), cuts);
}

// The line kernel P_2(x) = integral over y of W_2D(sqrt(x^2 + y^2)).
template <typename Def>
double line_kernel(double x) {
  using K = Kernel<Def, 2>;
  std::vector<double> cuts;
  for (const double b : Def::breakpoints) {
    if (b * h > x) cuts.push_back(std::sqrt(b * b * h * h - x * x));
  }
  return 2.0
         * integrate([&](double y) { return K::W(std::sqrt(x * x + y * y), h); }, 0.0, cuts.back(),
                     cuts, h / 64.0);
}

// Cylindrical: with y = 2 sqrt(r_i r_j) sin(phi/2), exactly
//   sqrt(r_i r_j) W = 2 integral_0^(2 sqrt(r_i r_j)) W_2D(sqrt(x^2 + y^2)) dy / sqrt(1 - z),
// z = y^2 / (4 r_i r_j), so sqrt(r_i r_j) W >= P_2(x), larger by at most the factor
// (1 - z_max)^-1/2 - 1, z_max = (s^2 h^2 - x^2) / (4 r_i r_j) ~ (s h / 2r)^2.
TYPED_TEST(CurvilinearKernelProperties, PlanarLimitFarFromTheOrigin) {
  using Def = typename TypeParam::Definition;
  const TypeParam kernel;
  const double s = TypeParam::support;
  Worst excess;
  for (const double eta : {10.0, 20.0, 50.0}) {
    const double ri = eta * h;
    for (int k = 0; k <= 60; ++k) {
      const double x = s * h * (2.0 * k / 60 - 1.0) * 0.999, rj = ri + x;
      const double w = kernel.W(ri, rj, h);
      if constexpr (TypeParam::cartesian_dim == 3) {
        const double slab = slab_kernel<Def>(std::abs(x));
        EXPECT_TRUE(close_abs(ri * rj * w, slab, 3e-8 * slab_kernel<Def>(0.0),
                              label<TypeParam>() + " r_i r_j W at r/h " + std::to_string(eta)));
      } else {
        const double line = line_kernel<Def>(std::abs(x)), scaled = std::sqrt(ri * rj) * w;
        const double z_max = (s * s * h * h - x * x) / (4.0 * ri * rj);
        const double bound = (1.0 / std::sqrt(1.0 - z_max) - 1.0) * line;
        const double slack = 3e-8 * line_kernel<Def>(0.0);
        EXPECT_GE(scaled, line - slack) << label<TypeParam>() << " r/h " << eta << " x/h " << x / h;
        EXPECT_LE(scaled, line + bound + slack)
            << label<TypeParam>() << " r/h " << eta << " x/h " << x / h;
        if (eta == 50.0) excess.add(scaled, line, line_kernel<Def>(0.0), ri, rj);
      }
    }
  }
  if constexpr (TypeParam::cartesian_dim == 3) {
    // The limit is not the 1D kernel of the same profile.
    const double planar = Kernel<Def, 1>::W(0.0, h);
    EXPECT_GT(std::abs(slab_kernel<Def>(0.0) - planar), 1e-2 * planar);
  } else {
    std::printf("%s: sqrt(r_i r_j) W - P_2 at r/h = 50: %.1e of P_2(0)\n",
                label<TypeParam>().c_str(), excess.error);
  }
}

TEST(SphericalCubicSpline, SlabLimitIsSevenTenthsOverH) {
  EXPECT_TRUE(close_abs(slab_kernel<CubicSpline>(0.0), 0.7 / h, 1e-13, "P_3(0)"));
  EXPECT_TRUE(close_abs(Kernel<CubicSpline, 1>::W(0.0, h), 2.0 / (3.0 * h), 1e-13, "W_1D(0)"));
}

// Tables are read from many threads (OpenMP pair loops): the first use from several threads at
// once builds one table, and every thread reads the same values.
TEST(CurvilinearTable, ReadsFromManyThreadsAgree) {
  constexpr int threads = 4;
  std::vector<std::vector<double>> values(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&values, t] {
      const TabulatedCurvilinearKernel<QuinticSpline, 2> kernel;
      for (int k = 0; k < 1000; ++k) {
        const double ri = 0.01 + 0.003 * k, rj = ri + 0.4 * std::sin(k);
        values[t].push_back(kernel.W(ri, std::abs(rj), h));
      }
    });
  }
  for (std::thread& t : pool) t.join();
  for (int t = 1; t < threads; ++t) EXPECT_EQ(values[t], values[0]) << "thread " << t;
  const CurvilinearTable* first = &curvilinear_table<QuinticSpline, 2>();
  const CurvilinearTable* again = &curvilinear_table<QuinticSpline, 2>();
  EXPECT_EQ(first, again);
}

TEST(CurvilinearTable, RejectsAResolutionThatMissesABreakpoint) {
  const RadialProfile quartic = radial_profile<Kernel<QuarticSpline, 3>>();
  EXPECT_THROW(CurvilinearTable(quartic, 3, {3, 16}), std::invalid_argument);
  EXPECT_THROW(CurvilinearTable(quartic, 1, {64, 16}), std::invalid_argument);
  EXPECT_NO_THROW(CurvilinearTable(quartic, 3, {4, 16}));
}

// The planar kernel is the 1D kernel of the separation, with dW/dr_j = -dW/dr_i.
TEST(PlanarKernel, IsTheOneDimensionalKernelOfTheSeparation) {
  using K1 = Kernel<WendlandC4, 1>;
  constexpr CurvilinearKernel<WendlandC4, 1> planar;
  for (const double x : {-1.9, -0.7, 0.0, 0.3, 1.2, 2.5}) {
    const double ri = 3.0 + x * h, r = std::abs(ri - 3.0);
    const CurvilinearSample s = planar.sample(ri, 3.0, h);
    EXPECT_DOUBLE_EQ(s.w, K1::W(r, h));
    EXPECT_DOUBLE_EQ(s.dw_dri, K1::dWdr(r, h) * (x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0)));
    EXPECT_DOUBLE_EQ(s.dw_drj, -s.dw_dri);
    EXPECT_DOUBLE_EQ(s.dw_dh, K1::dWdh(r, h));
  }
}

}  // namespace
}  // namespace shockbench::solver
