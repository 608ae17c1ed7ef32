#pragma once
// Artificial viscosity and conductivity of one particle pair, as plain functions of pair
// quantities. Every argument that mixes i and j is a symmetric mean (c_bar, rho_bar, h_bar), and
// v_ij . x_ij is the same number seen from either side (negating both vectors is exact), so the
// approaching test and Pi_ij agree bit for bit between the i and j sides of a gather loop.
//
// Sign conventions: x_ij = x_i - x_j, v_ij = v_i - v_j, w = v_ij . x_hat_ij; approaching pairs
// have w < 0. Pi_ij >= 0 enters dv_i/dt = -sum_j m_j Pi_ij grad_i W_bar_ij and
// du_i/dt = 1/2 sum_j m_j Pi_ij v_ij . grad_i W_bar_ij (>= 0: viscosity only heats).

#include <algorithm>
#include <cmath>

namespace shockbench::solver {

// Monaghan 1992: Pi = (-alpha c_bar mu + beta mu^2)/rho_bar, mu = h_bar v_ij.x_ij/(r^2 + eps
// h_bar^2) for v_ij.x_ij < 0, else 0. v_dot_x = v_ij . x_ij (not normalised), r2 = |x_ij|^2.
inline double alpha_beta_viscosity(double v_dot_x, double r2, double h_bar, double c_bar,
                                   double rho_bar, double alpha, double beta, double epsilon) {
  if (!(v_dot_x < 0.0)) return 0.0;
  const double mu = h_bar * v_dot_x / (r2 + epsilon * h_bar * h_bar);
  return (-alpha * c_bar * mu + beta * mu * mu) / rho_bar;
}

// Pairwise signal speed v_sig = c_i + c_j - beta min(w, 0) (Monaghan 1997; Price 2012 sec. 4).
// Used by the signal-velocity viscosity and, for either viscosity form, by the time step.
inline double signal_speed(double c_i, double c_j, double w, double beta) {
  return c_i + c_j - beta * std::min(w, 0.0);
}

// Monaghan 1997 as in Price 2012 sec. 4: Pi = -1/2 alpha v_sig w / rho_bar for w < 0, else 0.
inline double signal_velocity_viscosity(double w, double c_i, double c_j, double rho_bar,
                                        double alpha, double beta) {
  const double approach = std::min(w, 0.0);  // branch-free, as above
  return -0.5 * alpha * signal_speed(c_i, c_j, approach, beta) * approach / rho_bar;
}

// Price 2008 artificial conductivity for hydrodynamics: the pair's rate factor
//   du_i/dt += m_j * conductivity(...) * (u_i - u_j) * dW_bar/dr,
// = alpha_u v_sig^u / rho_bar with v_sig^u = sqrt(|P_i - P_j| / rho_bar). dW_bar/dr <= 0, so heat
// flows from the hotter particle, and the pair term is antisymmetric (energy is conserved).
inline double conductivity(double p_i, double p_j, double rho_bar, double alpha_u) {
  return alpha_u * std::sqrt(std::abs(p_i - p_j) / rho_bar) / rho_bar;
}

}  // namespace shockbench::solver
