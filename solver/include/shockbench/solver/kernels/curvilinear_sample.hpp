#pragma once
// What a 1D curvilinear kernel gives a pair loop (docs/method.md sec. 10): W(r_i, r_j, h) and its
// partial derivatives. The kernel is not a function of r_i - r_j alone, so both position
// derivatives are kept; dW/dh is for the grad-h terms.

#include <shockbench/solver/kernels/curvilinear_integrals.hpp>

namespace shockbench::solver {

struct CurvilinearSample {
  double w = 0.0;       // W(r_i, r_j, h), units length^-d
  double dw_dri = 0.0;  // dW/dr_i
  double dw_drj = 0.0;  // dW/dr_j
  double dw_dh = 0.0;   // dW/dh at fixed r_i, r_j
};

// W = sigma h^-d K(u, v), u = |r_i - r_j| / h, v = (r_i + r_j) / h, from K and its partials
// (dimension d = Dim, normalisation sigma of the d-dimensional Cartesian kernel).
template <int Dim>
constexpr CurvilinearSample scale_curvilinear(double sigma, double ri, double rj, double h_inv,
                                              CurvilinearValue k) {
  double scale = sigma * h_inv;
  for (int d = 1; d < Dim; ++d) scale *= h_inv;
  const double sign = ri > rj ? 1.0 : (ri < rj ? -1.0 : 0.0);
  const double u = (ri - rj) * sign * h_inv, v = (ri + rj) * h_inv;
  const double w = scale * k.k;
  const double du = scale * h_inv * k.k_u * sign, dv = scale * h_inv * k.k_v;
  return {w, dv + du, dv - du, -h_inv * (Dim * w + scale * (u * k.k_u + v * k.k_v))};
}

}  // namespace shockbench::solver
