#pragma once
// Minimal brute-force SPH sums for boundary tests, independent of the solver's loops: the
// cubic-spline summation density and the pressure-gradient acceleration of a uniform state.

#include <cstddef>
#include <vector>

#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/solver/neighbours/brute_force_search.hpp>

namespace shockbench::solver::test {

// rho_i = sum_j m_j W(|x_i - x_j|, h_i) over all particles (reals, buffers, ghosts), j = i
// included, for the first n_real particles.
template <int Dim>
std::vector<double> summation_density(const ParticleSet<Dim>& p, const Box<Dim>& box,
                                      std::size_t n_real) {
  using K = Kernel<CubicSpline, Dim>;
  const NeighbourList list = brute_force_neighbours(p, box, K::support);
  std::vector<double> rho(n_real);
  for (std::size_t i = 0; i < n_real; ++i) {
    rho[i] = p.m[i] * K::W(0.0, p.h[i]);
    for (const auto j : list.of(i)) {
      rho[i] += p.m[j] * K::W(box.separation(p.x[i], p.x[j]).norm(), p.h[i]);
    }
  }
  return rho;
}

// a_i = -sum_j m_j (P/rho^2 + P/rho^2) grad_i W(|x_ij|, h_i) for a uniform state (P, rho): the
// SPH momentum equation's pressure term (docs/method.md sec. 1.3) with every particle at the same
// pressure and density, so any nonzero result is the boundary's (or the lattice's) error.
template <int Dim>
std::vector<Vec<Dim>> uniform_pressure_acceleration(const ParticleSet<Dim>& p, const Box<Dim>& box,
                                                    std::size_t n_real, double pressure,
                                                    double rho) {
  using K = Kernel<CubicSpline, Dim>;
  const NeighbourList list = brute_force_neighbours(p, box, K::support);
  const double factor = 2.0 * pressure / (rho * rho);
  std::vector<Vec<Dim>> a(n_real, Vec<Dim>::Zero());
  for (std::size_t i = 0; i < n_real; ++i) {
    for (const auto j : list.of(i)) {
      const Vec<Dim> dx = box.separation(p.x[i], p.x[j]);
      const double r = dx.norm();
      if (r == 0.0) continue;
      a[i] -= p.m[j] * factor * K::dWdr(r, p.h[i]) / r * dx;
    }
  }
  return a;
}

}  // namespace shockbench::solver::test
