#pragma once
// Gauss-Legendre quadrature for the curvilinear kernel tables and the kernel tests (solver/ links
// no GSL).
// An n-point rule is exact for polynomials of degree <= 2n - 1, so a polynomial piece of a kernel
// profile is integrated exactly up to round-off.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace shockbench::solver::kernels {

template <std::size_t N>
struct GaussLegendre {
  std::array<double, N> x{};  // nodes on [-1, 1]
  std::array<double, N> w{};  // weights, summing to 2

  GaussLegendre() {
    // Newton iteration on P_N from cos(pi (i + 3/4) / (N + 1/2)); P_N and P_N' by the three-term
    // recurrence (Abramowitz & Stegun 22.7.10).
    for (std::size_t i = 0; i < N; ++i) {
      double z = std::cos(std::numbers::pi * (double(i) + 0.75) / (double(N) + 0.5));
      double dp = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = z;
        for (std::size_t k = 2; k <= N; ++k) {
          const double p2 = ((2.0 * double(k) - 1.0) * z * p1 - (double(k) - 1.0) * p0) / double(k);
          p0 = p1;
          p1 = p2;
        }
        dp = double(N) * (z * p1 - p0) / (z * z - 1.0);
        const double step = p1 / dp;
        z -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }

  // Integral over [a, b] of g, which returns any type with + and * by double.
  template <typename G>
  auto integrate(G&& g, double a, double b) const {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    auto sum = w[0] * g(mid + half * x[0]);
    for (std::size_t i = 1; i < N; ++i) sum = sum + w[i] * g(mid + half * x[i]);
    return half * sum;
  }
};

}  // namespace shockbench::solver::kernels
