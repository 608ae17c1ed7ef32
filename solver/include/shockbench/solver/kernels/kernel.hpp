#pragma once
// SPH kernels as policy classes. A definition gives the dimensionless profile f(q) and its
// derivative, the support radius in units of h, and the normalisation sigma_d that makes
//   W(r, h) = sigma_d / h^d * f(r / h)
// integrate to one in d dimensions. One generic wrapper, Kernel<Def, Dim>, turns any definition
// into W, dW/dr and dW/dh. Adding a kernel is one struct plus one line in KernelType.
//
// A definition provides (see kernels/cubic_spline.hpp):
//   name           std::string_view, the name parse_kernel accepts
//   support        support radius in units of h
//   breakpoints    std::array of the ends of the polynomial pieces in units of h (last = support)
//   norm           std::array<double, 3>: sigma_1, sigma_2, sigma_3
//   default_eta    h = eta (m/rho)^(1/d), with its source in a comment
//   f(q), df(q)    profile and df/dq; or template <int Dim> f, df when the profile depends on
//                  the dimension (Wendland functions).
// Profiles are written branch-free (truncated powers, kernels/truncated_power.hpp) so a loop
// over pairs that calls W_and_dWdr vectorises.

#include <shockbench/solver/kernels/cubic_spline.hpp>
#include <shockbench/solver/kernels/quartic_spline.hpp>
#include <shockbench/solver/kernels/quintic_spline.hpp>
#include <shockbench/solver/kernels/wendland.hpp>

namespace shockbench::solver {

namespace detail {
template <typename Def, int Dim>
concept DimensionDependentProfile = requires(double q) {
  Def::template f<Dim>(q);
};
}  // namespace detail

// Kernel value and radial derivative at one separation.
struct KernelSample {
  double w;     // W(r, h), units length^-d
  double dwdr;  // dW/dr(r, h) <= 0, units length^-(d+1)
};

template <typename Def, int Dim>
struct Kernel {
  static_assert(Dim >= 1 && Dim <= 3, "Kernel: Dim must be 1, 2 or 3");
  using Definition = Def;
  static constexpr int dim = Dim;
  static constexpr double sigma = Def::norm[Dim - 1];
  static constexpr double support = Def::support;  // in units of h

  // Profile of this dimension, q = r/h >= 0.
  static constexpr double f(double q) {
    if constexpr (detail::DimensionDependentProfile<Def, Dim>) {
      return Def::template f<Dim>(q);
    } else {
      return Def::f(q);
    }
  }
  static constexpr double df(double q) {
    if constexpr (detail::DimensionDependentProfile<Def, Dim>) {
      return Def::template df<Dim>(q);
    } else {
      return Def::df(q);
    }
  }

  static constexpr double h_power(double h) {
    if constexpr (Dim == 1) return h;
    if constexpr (Dim == 2) return h * h;
    return h * h * h;
  }
  // r >= 0 the separation, h > 0 the smoothing length (same length unit).
  // Kernel value.
  static constexpr double W(double r, double h) { return sigma / h_power(h) * f(r / h); }
  // Radial derivative dW/dr (<= 0).
  static constexpr double dWdr(double r, double h) { return sigma / (h_power(h) * h) * df(r / h); }
  // Derivative with respect to h at fixed r: -(d f(q) + q f'(q)) sigma / h^(d+1).
  static constexpr double dWdh(double r, double h) {
    const double q = r / h;
    return -sigma / (h_power(h) * h) * (Dim * f(q) + q * df(q));
  }
  // W and dW/dr together for pair loops, from the precomputed h_inv = 1/h: no division, one
  // shared set of truncated powers. Inlined into a loop over pairs this vectorises; the
  // gradient vector is dwdr * dx / r.
  static constexpr KernelSample W_and_dWdr(double r, double h_inv) {
    const double q = r * h_inv;
    const double s = sigma * h_power(h_inv);
    return {s * f(q), s * h_inv * df(q)};
  }
};

}  // namespace shockbench::solver
