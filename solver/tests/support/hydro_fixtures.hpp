#pragma once
// Particle sets shared by the hydro unit tests: cubic lattices (periodic or open boxes), jittered
// lattices with random masses and velocities, and the direct lattice-sum oracle for densities.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/solver/neighbours/brute_force_search.hpp>

namespace shockbench::solver::testing {

using Cubic1 = Kernel<CubicSpline, 1>;
using Cubic2 = Kernel<CubicSpline, 2>;
using Cubic3 = Kernel<CubicSpline, 3>;

template <int Dim>
Box<Dim> unit_box(bool periodic) {
  Box<Dim> box;
  for (int k = 0; k < Dim; ++k) box.periodic[k] = periodic;
  return box;
}

// n^Dim particles at cell centres (k + 1/2) dx of the unit cube, density rho0 (m = rho0 dx^d),
// h = eta dx, internal energy u0, at rest, Omega = 1.
template <int Dim>
ParticleSet<Dim> lattice(int n, double rho0, double eta, double u0 = 1.0) {
  const double dx = 1.0 / n;
  std::size_t count = 1;
  for (int k = 0; k < Dim; ++k) count *= static_cast<std::size_t>(n);
  ParticleSet<Dim> p;
  p.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    // ParticleSet::resize leaves Eigen vectors uninitialised (Eigen's default constructor).
    p.x[i].setZero();
    p.v[i].setZero();
    p.a[i].setZero();
    std::size_t rest = i;
    for (int k = 0; k < Dim; ++k) {
      p.x[i][k] = (static_cast<double>(rest % static_cast<std::size_t>(n)) + 0.5) * dx;
      rest /= static_cast<std::size_t>(n);
    }
    p.m[i] = rho0 * std::pow(dx, Dim);
    p.h[i] = eta * dx;
    p.u[i] = u0;
    p.rho[i] = rho0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

// A lattice displaced by up to `jitter` dx per coordinate, masses varied by +-mass_spread,
// velocities uniform in [-v_max, v_max]^d, u in [0.5, 1.5] u0 (fixed seed).
template <int Dim>
ParticleSet<Dim> jittered(int n, double eta, double jitter, double mass_spread, double v_max,
                          unsigned seed) {
  ParticleSet<Dim> p = lattice<Dim>(n, 1.0, eta);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double dx = 1.0 / n;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < Dim; ++k) {
      p.x[i][k] += jitter * dx * unit(rng);
      p.v[i][k] = v_max * unit(rng);
    }
    p.m[i] *= 1.0 + mass_spread * unit(rng);
    p.u[i] = 1.0 + 0.5 * unit(rng);
  }
  return p;
}

// Exact lattice sum oracle: density at a site of an infinite cubic lattice of spacing dx and
// particle mass m, sum over integer offsets of m W(|offset| dx, h) (self included).
template <typename K>
double lattice_density(double m, double dx, double h) {
  constexpr int Dim = K::dim;
  const int reach = static_cast<int>(std::ceil(K::support * h / dx)) + 1;
  double sum = 0.0;
  int idx[3] = {0, 0, 0};
  const int side = 2 * reach + 1;
  int total = 1;
  for (int k = 0; k < Dim; ++k) total *= side;
  for (int t = 0; t < total; ++t) {
    int rest = t;
    double r2 = 0.0;
    for (int k = 0; k < Dim; ++k) {
      idx[k] = rest % side - reach;
      rest /= side;
      r2 += (idx[k] * dx) * (idx[k] * dx);
    }
    sum += m * K::W(std::sqrt(r2), h);
  }
  return sum;
}

// Lattice sum of -(1/d) sum_j r_j dW/dr(r_j, h) m / rho: the factor kappa by which the SPH
// estimates of div v and curl v of a linear field v = A x differ from tr A and curl A on a
// cubic lattice (by its symmetry, sum_j x_k x_l F(r) = delta_kl (1/d) sum_j r^2 F(r)).
template <typename K>
double lattice_gradient_factor(double m, double dx, double h, double rho_times_omega) {
  constexpr int Dim = K::dim;
  const int reach = static_cast<int>(std::ceil(K::support * h / dx)) + 1;
  const int side = 2 * reach + 1;
  int total = 1;
  for (int k = 0; k < Dim; ++k) total *= side;
  double sum = 0.0;
  for (int t = 0; t < total; ++t) {
    int rest = t;
    double r2 = 0.0;
    for (int k = 0; k < Dim; ++k) {
      const int o = rest % side - reach;
      rest /= side;
      r2 += (o * dx) * (o * dx);
    }
    const double r = std::sqrt(r2);
    sum += m * r * K::dWdr(r, h);
  }
  return -sum / (Dim * rho_times_omega);
}

// Density pass with the brute-force list built at radius_factor h, rebuilt (on the reported
// particles only) until every h is within reach. Returns the number of rebuilds.
template <typename K, int Dim>
int density_until_complete(ParticleSet<Dim>& p, std::size_t n_active, const Box<Dim>& box,
                           const Scheme& scheme, double radius_factor, DensityWorkspace<Dim>& work,
                           double dt_since_previous = 0.0) {
  NeighbourList list = brute_force_neighbours(p, box, radius_factor);
  std::vector<double> reach;
  fill_reach(p, radius_factor, p.size(), reach);
  DensityOptions options;
  options.dt_since_previous = dt_since_previous;
  DensityReport report = density_loop<K, Dim>(p, n_active, list, reach, box, scheme, work, options);
  int rebuilds = 0;
  while (!report.complete() && rebuilds < 10) {
    ++rebuilds;
    const std::vector<std::uint32_t> again = report.out_of_reach;
    list = brute_force_neighbours(p, box, radius_factor);
    fill_reach(p, radius_factor, p.size(), reach);
    options.only = again;
    report = density_loop<K, Dim>(p, n_active, list, reach, box, scheme, work, options);
  }
  return rebuilds;
}

}  // namespace shockbench::solver::testing
