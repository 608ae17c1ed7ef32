#pragma once
// The force interaction of one particle pair: its contribution to dv_i/dt and du_i/dt, and the
// pair's signal speed. A plain inline function of two small per-particle records, free of
// threading and storage (SPH-EXA style), so it can be tested on two particles. The gather loop
// (forces.hpp) evaluates it from both sides of every pair; the pair terms are antisymmetric, so
// momentum is conserved to round-off and the exact rates conserve sum m (v^2/2 + u).
//
// grad_h (Price 2012 eqs. (43)-(45)), A_i = P_i/(Omega_i rho_i^2):
//   dv_i/dt = -sum_j m_j [A_i dW_ij(h_i) + A_j dW_ij(h_j) + Pi_ij dW_bar] x_hat_ij
//   du_i/dt =  sum_j m_j [A_i dW_ij(h_i) + 1/2 Pi_ij dW_bar] w_ij + conduction
// monaghan92 (Monaghan 1992), A_i = P_i/rho_i^2:
//   dv_i/dt = -sum_j m_j [(A_i + A_j) + Pi_ij] dW_bar x_hat_ij
//   du_i/dt =  sum_j m_j [A_i + 1/2 Pi_ij] dW_bar w_ij + conduction
// with dW(h) = dW/dr(r_ij, h), dW_bar = (dW(h_i) + dW(h_j))/2 (kernel average, Hernquist & Katz
// 1989), w_ij = v_ij . x_hat_ij, Pi_ij from viscosity.hpp times the mean switch factor s_bar, and
// conduction = m_j alpha_u v_sig^u (u_i - u_j)/rho_bar dW_bar (Price 2008). The dissipative terms
// use dW_bar without Omega in both forms.

#include <cmath>

#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/core/vector.hpp>
#include <shockbench/solver/hydro/viscosity.hpp>

namespace shockbench::solver {

// The scalars of one particle that the pair interaction reads.
struct PairSide {
  double h = 0.0;
  double h_inv = 0.0;
  double grad_norm = 0.0;  // sigma / h^(d+1): dW/dr = grad_norm f'(r/h)
  double m = 0.0;
  double rho = 0.0;
  double c = 0.0;              // sound speed
  double pressure_term = 0.0;  // A_i: P/(Omega rho^2) (grad_h) or P/rho^2 (monaghan92)
  double visc_scale = 1.0;     // s_i: 1, Balsara f_i, or alpha_i/alpha
  double p = 0.0;              // pressure (conduction)
  double u = 0.0;              // specific internal energy (conduction)
};

// What the force loop reads of one particle, packed and aligned to two cache lines; the first
// line holds x, v, h, 1/h: all the cut-off test and the separation need.
template <int Dim>
struct alignas(64) ForceSource {
  Vec<Dim> x = Vec<Dim>::Zero();
  Vec<Dim> v = Vec<Dim>::Zero();
  PairSide side;
};

// Compile-time choice of the pair equations (see with_formulation in the force loops,
// hydro/force_loops.hpp). MeanH: both sides use dW/dr at h_ij = (h_a + h_b)/2 (Scheme::pair_kernel
// mean_h; with monaghan92 only).
template <MomentumForm M, ViscosityForm V, bool Conduction, bool MeanH = false>
struct Formulation {
  static constexpr MomentumForm momentum = M;
  static constexpr ViscosityForm viscosity = V;
  static constexpr bool conduction = Conduction;
  static constexpr bool mean_h = MeanH;
};

struct PairCoefficients {
  double alpha = 1.0;
  double beta = 2.0;
  double epsilon = 0.01;
  double alpha_u = 1.0;
  static PairCoefficients from(const Scheme& s) { return {s.alpha, s.beta, s.epsilon, s.alpha_u}; }
};

// The scalar result of one pair for particle a: dv_a/dt = -radial x_ab, du_a/dt = du_dt.
struct PairScalars {
  double radial;  // m_b (force magnitude) / r
  double du_dt;
  double v_sig;  // pairwise signal speed (time step)
};

// What both sides of a pair share: the kernel gradients, w = v_ab . x_hat_ab (the same number
// from either side), 1/r and the viscous Pi_ab (times s_bar).
struct PairCore {
  double dW_a, dW_b, dW_bar, w, r_inv, pi;
};

template <typename K, typename Form>
inline PairCore pair_core(const PairSide& a, const PairSide& b, double r2, double v_dot_x,
                          const PairCoefficients& c) {
  PairCore out;
  const double r = std::sqrt(r2);
  out.r_inv = 1.0 / r;
  if constexpr (Form::mean_h) {
    // sigma / h_ij^(d+1) f'(r / h_ij) = [sigma / h_a^d] (h_a / h_ij)^d / h_ij, from side a's
    // grad_norm = sigma / h_a^(d+1) (no pow per pair).
    const double h_ij_inv = 2.0 / (a.h + b.h);
    const double scale = a.grad_norm * a.h;
    const double ratio = a.h * h_ij_inv;
    out.dW_bar = scale * K::h_power(ratio) * h_ij_inv * K::df(r * h_ij_inv);
    out.dW_a = out.dW_bar;
    out.dW_b = out.dW_bar;
  } else {
    out.dW_a = a.grad_norm * K::df(r * a.h_inv);
    out.dW_b = b.grad_norm * K::df(r * b.h_inv);
    out.dW_bar = 0.5 * (out.dW_a + out.dW_b);
  }
  out.w = v_dot_x * out.r_inv;
  const double rho_bar = 0.5 * (a.rho + b.rho);
  const double s_bar = 0.5 * (a.visc_scale + b.visc_scale);
  double pi;
  if constexpr (Form::viscosity == ViscosityForm::alpha_beta) {
    pi = alpha_beta_viscosity(v_dot_x, r2, 0.5 * (a.h + b.h), 0.5 * (a.c + b.c), rho_bar, c.alpha,
                              c.beta, c.epsilon);
  } else {
    pi = signal_velocity_viscosity(out.w, a.c, b.c, rho_bar, c.alpha, c.beta);
  }
  out.pi = pi * s_bar;
  return out;
}

// The pair's radial force magnitude (dv_a/dt = -m_b force x_hat) and side a's work rate per unit
// m_b w (du_a/dt = m_b work w), both sides in one form.
template <typename Form>
inline double pair_force(const PairSide& a, const PairSide& b, const PairCore& k) {
  double force;
  if constexpr (Form::momentum == MomentumForm::grad_h) {
    force = a.pressure_term * k.dW_a + b.pressure_term * k.dW_b;
  } else {
    force = (a.pressure_term + b.pressure_term) * k.dW_bar;
  }
  return force + k.pi * k.dW_bar;
}
template <typename Form>
inline double pair_work(const PairSide& a, const PairCore& k, double dW_own) {
  const double work = Form::momentum == MomentumForm::grad_h ? a.pressure_term * dW_own
                                                             : a.pressure_term * k.dW_bar;
  return work + 0.5 * k.pi * k.dW_bar;
}

// The pair interaction in scalars only (so a loop over neighbours can be vectorised): r2 =
// |x_ab|^2 > 0 and v_dot_x = v_ab . x_ab, with x_ab = x_a - x_b and v_ab = v_a - v_b.
template <typename K, typename Form>
inline PairScalars pair_interaction(const PairSide& a, const PairSide& b, double r2, double v_dot_x,
                                    const PairCoefficients& c) {
  const PairCore k = pair_core<K, Form>(a, b, r2, v_dot_x, c);
  const double force = pair_force<Form>(a, b, k);
  double du = b.m * pair_work<Form>(a, k, k.dW_a) * k.w;
  if constexpr (Form::conduction) {
    const double rho_bar = 0.5 * (a.rho + b.rho);
    du += b.m * conductivity(a.p, b.p, rho_bar, c.alpha_u) * (a.u - b.u) * k.dW_bar;
  }
  return {b.m * force * k.r_inv, du, signal_speed(a.c, b.c, k.w, c.beta)};
}

// Both sides of a pair at once, for a loop that visits each pair once: dv_a/dt = -m_b radial
// x_ab, dv_b/dt = +m_a radial x_ab, du_a/dt = m_b du_a, du_b/dt = m_a du_b. The same equations
// as pair_interaction (which a gather evaluates from each side), so the two sweeps agree to
// round-off.
struct PairBoth {
  double radial;  // force / r, without the mass
  double du_a;    // per unit m_b
  double du_b;    // per unit m_a
  double v_sig;
};

template <typename K, typename Form>
inline PairBoth pair_interaction_both(const PairSide& a, const PairSide& b, double r2,
                                      double v_dot_x, const PairCoefficients& c) {
  const PairCore k = pair_core<K, Form>(a, b, r2, v_dot_x, c);
  PairBoth out;
  out.radial = pair_force<Form>(a, b, k) * k.r_inv;
  out.du_a = pair_work<Form>(a, k, k.dW_a) * k.w;
  out.du_b = pair_work<Form>(b, k, k.dW_b) * k.w;
  if constexpr (Form::conduction) {
    const double rho_bar = 0.5 * (a.rho + b.rho);
    const double heat = conductivity(a.p, b.p, rho_bar, c.alpha_u) * (a.u - b.u) * k.dW_bar;
    out.du_a += heat;
    out.du_b -= heat;
  }
  out.v_sig = signal_speed(a.c, b.c, k.w, c.beta);
  return out;
}

template <int Dim>
struct PairRates {
  Vec<Dim> dv_dt;  // contribution to dv_a/dt
  double du_dt;    // contribution to du_a/dt
  double v_sig;    // pairwise signal speed (time step)
};

// Contribution of b to particle a. x_ab = x_a - x_b (minimum image), r2 = |x_ab|^2 > 0.
template <typename K, typename Form, int Dim>
inline PairRates<Dim> force_pair(const ForceSource<Dim>& a, const ForceSource<Dim>& b,
                                 const Vec<Dim>& x_ab, double r2, const PairCoefficients& c) {
  const PairScalars s = pair_interaction<K, Form>(a.side, b.side, r2, (a.v - b.v).dot(x_ab), c);
  return {-s.radial * x_ab, s.du_dt, s.v_sig};
}

}  // namespace shockbench::solver
