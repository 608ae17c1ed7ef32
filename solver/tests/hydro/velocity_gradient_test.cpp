// div v and |curl v| of the density pass for a linear field v = A x + b on an open lattice.
// Exact structure: by the cubic symmetry of the lattice, the SPH estimates are kappa tr A and
// kappa |curl A|, kappa the lattice sum of lattice_gradient_factor (checked to round-off).
// Against the exact tr A and |curl A|:
//  - fixed h: kappa - 1 is the lattice gradient error of M4 at eta = 1.2, +2.1 % (1D), -0.9 %
//    (2D), -1.9 % (3D) from the lattice sums; stated tolerance 3 %;
//  - grad-h: Omega = 1 + h/(d rho) sum m dW/dh = -sum m r dW/dr/(d rho) on equal-mass uniform
//    particles, which is kappa's numerator, so div v / (Omega rho) is exact: tolerance 1e-10.

#include <array>
#include <cmath>

#include "support/hydro_fixtures.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;
using namespace shockbench::solver::testing;

template <int Dim>
using Matrix = Eigen::Matrix<double, Dim, Dim>;

// curl of v = A x: (A21 - A12, A02 - A20, A10 - A01) in 3D, A10 - A01 in 2D, 0 in 1D.
template <int Dim>
double curl_norm(const Matrix<Dim>& A) {
  if constexpr (Dim == 3) {
    return Vec<3>(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1)).norm();
  } else if constexpr (Dim == 2) {
    return std::abs(A(1, 0) - A(0, 1));
  } else {
    return 0.0;
  }
}

template <int Dim>
void check_linear_field(int n, SmoothingMode mode, const Matrix<Dim>& A) {
  using K = Kernel<CubicSpline, Dim>;
  const double eta = 1.2, dx = 1.0 / n;
  ParticleSet<Dim> p = lattice<Dim>(n, 1.0, eta);
  Vec<Dim> b;
  for (int k = 0; k < Dim; ++k) b[k] = 0.3 * (k + 1);  // a uniform drift changes nothing
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = A * p.x[i] + b;
  const Box<Dim> box = unit_box<Dim>(false);
  Scheme s;
  s.smoothing = mode;
  DensityWorkspace<Dim> work;
  density_until_complete<K, Dim>(p, p.size(), box, s, 1.3 * K::support, work);
  const double trace = A.trace();
  const double curl = curl_norm<Dim>(A);
  const double scale = A.norm();
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Interior: the whole kernel support (and one spacing more) lies inside the lattice.
    const double margin = K::support * p.h[i] + dx;
    bool interior = true;
    for (int k = 0; k < Dim; ++k) interior &= p.x[i][k] > margin && p.x[i][k] < 1.0 - margin;
    if (!interior) continue;
    ++checked;
    const double kappa = lattice_gradient_factor<K>(p.m[i], dx, p.h[i], p.rho[i] * p.omega[i]);
    ASSERT_TRUE(close_abs(p.div_v[i], kappa * trace, 1e-11 * scale, "div v vs kappa tr A"));
    ASSERT_TRUE(close_abs(p.curl_v[i], kappa * curl, 1e-11 * scale, "|curl v| vs kappa |curl A|"));
    const double tolerance = mode == SmoothingMode::fixed ? 3e-2 : 1e-10;
    ASSERT_TRUE(close_abs(p.div_v[i], trace, tolerance * scale, "div v vs exact tr A"));
    ASSERT_TRUE(close_abs(p.curl_v[i], curl, tolerance * scale, "|curl v| vs exact |curl A|"));
  }
  EXPECT_GT(checked, 0);
}

TEST(VelocityGradient, LinearFieldGivesTraceAndCurlOnLattices) {
  Matrix<1> a1;
  a1 << -0.7;
  Matrix<2> a2;
  a2 << 0.4, -1.1, 0.6, -0.9;
  Matrix<3> a3;
  a3 << 0.5, 0.2, -0.8, 1.3, -1.0, 0.4, 0.1, 0.7, 0.3;
  for (auto mode : {SmoothingMode::fixed, SmoothingMode::adaptive}) {
    check_linear_field<1>(40, mode, a1);
    check_linear_field<2>(16, mode, a2);
    check_linear_field<3>(11, mode, a3);
  }
}

TEST(VelocityGradient, PureShearHasNoDivergenceAndPureCompressionNoCurl) {
  Matrix<3> shear = Matrix<3>::Zero();
  shear(0, 1) = 1.0;  // v = (y, 0, 0)
  check_linear_field<3>(11, SmoothingMode::adaptive, shear);
  const Matrix<3> compression = -Matrix<3>::Identity();
  check_linear_field<3>(11, SmoothingMode::adaptive, compression);
}

}  // namespace
}  // namespace shockbench::solver
