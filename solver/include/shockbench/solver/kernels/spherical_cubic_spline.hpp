#pragma once
// The M4 cubic spline's 3D kernel integrated over spherical shells, in closed form (LLNL
// Spheral's SphericalBiCubicSplineKernel; docs/method.md sec. 10):
//   W(r_i, r_j, h) = [G(sigma_+) - G(sigma_-)] / (h r_i r_j),
//   sigma_+ = (r_i + r_j) / h, sigma_- = |r_i - r_j| / h,
//   G(q) = 2 integral_0^q s f(s) ds of the 3D-normalised M4 (sigma_3 = 1/pi, so 2 pi sigma_3 = 2):
//     q^2 - 3/4 q^4 + 3/10 q^5 on [0, 1), 2 q^2 - 2 q^3 + 3/4 q^4 - 1/10 q^5 - 1/10 on [1, 2),
//     7/10 beyond (checked against direct quadrature in curvilinear_kernel_test.cpp).
// Masses are per steradian: the integral of W(r', r, h) r'^2 dr' is 1.

#include <shockbench/solver/kernels/cubic_spline.hpp>
#include <shockbench/solver/kernels/curvilinear_sample.hpp>

namespace shockbench::solver {

class SphericalCubicSplineKernel {
 public:
  using Definition = CubicSpline;
  static constexpr int cartesian_dim = 3;
  static constexpr double support = CubicSpline::support;
  // r / h is raised to at least this (as Spheral does): a shell at r = 0 is a point, where
  // h r_i r_j vanishes; the difference of G loses about log10(r_j / r_i) digits, 5 at most.
  static constexpr double min_eta = 1e-5;

  static constexpr double G(double q) {
    if (q < 1.0) return q * q * (1.0 - q * q * (0.75 - 0.3 * q));
    if (q < 2.0) return q * q * (2.0 - q * (2.0 - q * (0.75 - 0.1 * q))) - 0.1;
    return 0.7;
  }
  // dG/dq = 2 q f(q).
  static constexpr double dG(double q) {
    if (q < 1.0) return q * (2.0 - q * q * (3.0 - 1.5 * q));
    if (q < 2.0) return q * (4.0 - q * (6.0 - q * (3.0 - 0.5 * q)));
    return 0.0;
  }

  constexpr CurvilinearSample sample(double ri, double rj, double h) const {
    const double h_inv = 1.0 / h;
    const double floor = min_eta * h;
    ri = ri > floor ? ri : floor;
    rj = rj > floor ? rj : floor;
    const double sign = ri > rj ? 1.0 : (ri < rj ? -1.0 : 0.0);
    const double minus = (ri - rj) * sign * h_inv, plus = (ri + rj) * h_inv;
    if (minus >= support) return {};
    const double inv = h_inv / (ri * rj);
    const double w = (G(plus) - G(minus)) * inv;
    const double dp = dG(plus) * h_inv * inv, dm = dG(minus) * h_inv * inv;
    return {w, dp - sign * dm - w / ri, dp + sign * dm - w / rj,
            -w * h_inv - (plus * dp - minus * dm)};
  }
  constexpr double W(double ri, double rj, double h) const { return sample(ri, rj, h).w; }
};

}  // namespace shockbench::solver
