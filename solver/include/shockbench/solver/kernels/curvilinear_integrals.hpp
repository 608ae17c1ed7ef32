#pragma once
// The dimensionless 1D curvilinear kernels by direct quadrature (docs/method.md sec. 10): the
// reference the tables of curvilinear_table.hpp are built from. With u = |r_i - r_j| / h and
// v = (r_i + r_j) / h, the kernel of a pair is W = sigma_d h^-d K(u, v), sigma_d and f those of
// the d-dimensional Cartesian kernel:
//   spherical   (d = 3)  K = 8 pi [F(v) - F(u)] / (v^2 - u^2),  F(q) = integral_0^min(q, s) x f(x)
//   dx cylindrical (d = 2)  K = 4 integral_0^(pi/2) f(sqrt(u^2 cos^2 psi + v^2 sin^2 psi)) dpsi.
// Both are symmetric in u and v and even in each, so they are defined for any u, v >= 0 (the
// physical pairs have v >= u). Accurate to a few units of round-off (checked against the tests'
// own quadrature in curvilinear_kernel_test.cpp).

#include <shockbench/solver/kernels/radial_profile.hpp>

namespace shockbench::solver {

// K(u, v) and its partial derivatives.
struct CurvilinearValue {
  double k = 0.0;
  double k_u = 0.0;
  double k_v = 0.0;
};

// cartesian_dim is 2 (cylindrical) or 3 (spherical); throws std::invalid_argument otherwise.
CurvilinearValue curvilinear_integral(const RadialProfile& profile, int cartesian_dim, double u,
                                      double v);

// The limit of v^(d-1) K(u, v) as v -> infinity, and its u-derivative (k_v is 0):
//   spherical   8 pi [F(s) - F(u)]
//   cylindrical 4 integral_0^inf f(sqrt(u^2 + y^2)) dy
// i.e. 2 pi sigma_3 [F(s) - F(u)] and sigma_2 integral f dy are the 3D and 2D kernels integrated
// over the plane (line) normal to r: the kernel that planar geometry is the large-radius limit of.
CurvilinearValue curvilinear_far_limit(const RadialProfile& profile, int cartesian_dim, double u);

}  // namespace shockbench::solver
