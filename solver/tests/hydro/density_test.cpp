#include <cmath>
#include <numbers>
#include <vector>

#include "support/hydro_fixtures.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;
using namespace shockbench::solver::testing;

Scheme scheme_with(SmoothingMode mode, double eta = 1.2) {
  Scheme s;
  s.smoothing = mode;
  s.eta = eta;
  return s;
}

// 1D M4 on an infinite lattice: by Poisson summation, sum_j dx W(j dx, h) = sum_k W_hat(2 pi k/dx)
// with W_hat(w) = sinc(w h/2)^4 (M4 is four boxes of width h convolved), so
// rho / rho0 = 1 + 2 sum_{k>=1} [sin(pi k eta)/(pi k eta)]^4, eta = h/dx.
double poisson_lattice_density_ratio(double eta) {
  double sum = 1.0;
  for (int k = 1; k <= 200000; ++k) {
    const double a = std::numbers::pi * k * eta;
    sum += 2.0 * std::pow(std::sin(a) / a, 4);
  }
  return sum;
}

TEST(Density, FixedH1DLatticeMatchesPoissonSum) {
  for (double eta : {1.2, 1.5, 2.0}) {
    ParticleSet<1> p = lattice<1>(64, 2.0, eta);
    const Box<1> box = unit_box<1>(true);
    DensityWorkspace<1> work;
    const NeighbourList list = brute_force_neighbours(p, box, Cubic1::support);
    const DensityReport report = density_loop<Cubic1, 1>(
        p, p.size(), list, {}, box, scheme_with(SmoothingMode::fixed, eta), work);
    EXPECT_TRUE(report.complete());
    EXPECT_EQ(report.updated, p.size());
    const double expected = 2.0 * poisson_lattice_density_ratio(eta);
    for (std::size_t i = 0; i < p.size(); ++i) {
      // Lattice positions carry ~1e-16 rounding; the series is summed to k^-3 ~ 1e-16.
      ASSERT_TRUE(close_rel(p.rho[i], expected, 1e-12, "1D lattice density vs Poisson sum"));
      ASSERT_EQ(p.omega[i], 1.0);
      ASSERT_EQ(p.h[i], eta / 64.0);
    }
  }
}

template <typename K, int Dim>
void check_fixed_lattice(int n) {
  const double eta = 1.2, rho0 = 1.5, dx = 1.0 / n;
  ParticleSet<Dim> p = lattice<Dim>(n, rho0, eta);
  const Box<Dim> box = unit_box<Dim>(true);
  DensityWorkspace<Dim> work;
  const NeighbourList list = brute_force_neighbours(p, box, K::support);
  std::vector<double> reach;
  fill_reach(p, K::support, p.size(), reach);
  const DensityReport report =
      density_loop<K, Dim>(p, p.size(), list, reach, box, scheme_with(SmoothingMode::fixed), work);
  ASSERT_TRUE(report.complete());
  const double oracle = lattice_density<K>(p.m[0], dx, eta * dx);
  // Continuum bound: the M4 lattice-sum error at eta = 1.2 is below 1% in 1-3D.
  EXPECT_TRUE(close_rel(oracle, rho0, 1e-2, "lattice-sum density vs continuum density"));
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(close_rel(p.rho[i], oracle, 1e-12, "density vs direct lattice sum"));
  }
}

TEST(Density, FixedH2DAnd3DLatticesMatchDirectLatticeSum) {
  check_fixed_lattice<Cubic1, 1>(40);
  check_fixed_lattice<Cubic2, 2>(16);
  check_fixed_lattice<Cubic3, 3>(10);
}

template <typename K, int Dim>
void check_adaptive_lattice(int n, double start_factor, bool expect_bisection) {
  const double eta = 1.2, rho0 = 0.7, dx = 1.0 / n;
  ParticleSet<Dim> p = lattice<Dim>(n, rho0, eta);
  for (auto& h : p.h) h *= start_factor;
  const Box<Dim> box = unit_box<Dim>(true);
  DensityWorkspace<Dim> work;
  // The list reaches 1.3 support eta dx whatever the starting h.
  const double list_radius = 1.3 * K::support * eta * dx;
  std::vector<double> reach(p.size(), list_radius);
  ParticleSet<Dim> wide = p;
  for (auto& h : wide.h) h = list_radius / K::support;
  const NeighbourList list = brute_force_neighbours(wide, box, K::support);
  const Scheme scheme = scheme_with(SmoothingMode::adaptive, eta);
  const DensityReport report = density_loop<K, Dim>(p, p.size(), list, reach, box, scheme, work);
  ASSERT_TRUE(report.complete());
  EXPECT_EQ(report.unconverged, 0u);
  if (expect_bisection) {
    EXPECT_GT(report.bisections, 0u) << "start factor " << start_factor;
  }

  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ratio = p.h[i] * std::pow(p.rho[i] / p.m[i], 1.0 / Dim);
    ASSERT_TRUE(close_rel(ratio, eta, 1e-6, "h (rho/m)^(1/d) vs eta"));
    if (i % 13 != 0) continue;  // the oracle checks below on a sample (they are slow in 3D)
    // rho is the summation density at the final h, and consistent with the lattice sum there.
    ASSERT_TRUE(close_rel(p.rho[i], lattice_density<K>(p.m[i], dx, p.h[i]), 1e-12,
                          "adaptive density vs direct lattice sum at its h"));
    ASSERT_TRUE(close_rel(p.rho[i], rho0, 1e-2, "adaptive lattice density vs continuum"));
    // Omega = 1 + h/(d rho) d rho/dh, here from a finite difference of the oracle.
    const double dh = 1e-5 * p.h[i];
    const double drho_dh =
        (lattice_density<K>(p.m[i], dx, p.h[i] + dh) - lattice_density<K>(p.m[i], dx, p.h[i] - dh))
        / (2.0 * dh);
    ASSERT_TRUE(close_abs(p.omega[i], 1.0 + p.h[i] * drho_dh / (Dim * p.rho[i]), 1e-7,
                          "Omega vs finite-difference oracle"));
  }
}

TEST(Density, GradHConvergesOnLatticesFromAGoodGuess) {
  check_adaptive_lattice<Cubic1, 1>(48, 1.02, false);
  check_adaptive_lattice<Cubic2, 2>(14, 0.98, false);
  check_adaptive_lattice<Cubic3, 3>(9, 1.01, false);
}

TEST(Density, BisectionFallbackRecoversFromBadInitialH) {
  // Far too small: only the self-contribution, rho_sum and rho_h both scale as h^-d, the Newton
  // slope vanishes and bisection must take over.
  check_adaptive_lattice<Cubic1, 1>(48, 0.02, true);
  check_adaptive_lattice<Cubic2, 2>(14, 0.03, true);
  check_adaptive_lattice<Cubic3, 3>(9, 0.05, true);
  // Far too large (at the list's reach): Newton in ln h recovers by itself.
  check_adaptive_lattice<Cubic2, 2>(14, 1.3, false);
  check_adaptive_lattice<Cubic3, 3>(9, 1.3, false);
}

TEST(Density, ReportsParticlesBeyondTheListsReachAndResumesOnThem) {
  const double eta = 1.2, dx = 1.0 / 12;
  ParticleSet<2> p = lattice<2>(12, 1.0, eta);
  const Box<2> box = unit_box<2>(true);
  const Scheme scheme = scheme_with(SmoothingMode::adaptive, eta);
  // A list built at h = 0.7 eta dx cannot hold the neighbours of the converged h = eta dx
  // (to the lattice error).
  for (auto& h : p.h) h = 0.7 * eta * dx;
  p.rho.assign(p.size(), -1.0);
  const ParticleSet<2> before = p;
  NeighbourList list = brute_force_neighbours(p, box, Cubic2::support);
  std::vector<double> reach;
  fill_reach(p, Cubic2::support, p.size(), reach);
  DensityWorkspace<2> work;
  DensityReport report = density_loop<Cubic2, 2>(p, p.size(), list, reach, box, scheme, work);
  ASSERT_EQ(report.out_of_reach.size(), p.size());
  EXPECT_EQ(report.updated, 0u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.h[i], reach[i] / Cubic2::support) << "h estimate must exceed the reach";
    EXPECT_EQ(p.rho[i], -1.0) << "fields of unconverged particles must be left alone";
  }
  // Rebuild from the estimated h with a 20 % skin; resume on the reported particles only.
  const double skin = 1.2 * Cubic2::support;
  list = brute_force_neighbours(p, box, skin);
  fill_reach(p, skin, p.size(), reach);
  DensityOptions options;
  const std::vector<std::uint32_t> again = report.out_of_reach;
  options.only = again;
  report = density_loop<Cubic2, 2>(p, p.size(), list, reach, box, scheme, work, options);
  ASSERT_TRUE(report.complete());
  EXPECT_EQ(report.updated, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(close_rel(p.h[i] * std::sqrt(p.rho[i] / p.m[i]), eta, 1e-6, "resumed h"));
  }

  // Fixed h beyond the reach is reported too, and h is kept.
  ParticleSet<2> q = before;
  for (auto& h : q.h) h = eta * dx;
  const DensityReport fixed =
      density_loop<Cubic2, 2>(q, q.size(), list, std::vector<double>(q.size(), 0.5 * dx), box,
                              scheme_with(SmoothingMode::fixed), work);
  EXPECT_EQ(fixed.out_of_reach.size(), q.size());
  EXPECT_EQ(q.h[0], eta * dx);
}

// The h iteration starts from predicted_h: on a lattice compressed homologously (v = -eps x, so
// div v = -2 eps and h shrinks by the factor 1 - eps dt) the guess is off by (eps dt)^2 / 2 =
// 2e-7, within the tolerance 1e-6, and every interior particle converges on its first density
// sum. Started from the previous h (off by eps dt = 1e-3) each needs at least two.
TEST(Density, PredictedHConvergesOnTheFirstSumUnderUniformCompression) {
  const int n = 24;
  const double eta = 1.2, dx = 1.0 / n, eps = 0.5, dt = 2e-3;
  ParticleSet<2> p = lattice<2>(n, 1.0, eta);
  const Box<2> box = unit_box<2>(false);
  const Scheme scheme = scheme_with(SmoothingMode::adaptive, eta);
  const Vec<2> centre(0.5, 0.5);
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = -eps * (p.x[i] - centre);
  // Interior: more than a list radius from the open edges, where the sums are the lattice's.
  std::vector<std::uint32_t> interior;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> d = p.x[i] - centre;
    if (std::max(std::abs(d[0]), std::abs(d[1])) < 0.5 - 4.0 * eta * dx) {
      interior.push_back(static_cast<std::uint32_t>(i));
    }
  }
  ASSERT_GT(interior.size(), 50u);
  const double list_radius = 1.3 * Cubic2::support;
  NeighbourList list = brute_force_neighbours(p, box, list_radius);
  std::vector<double> reach;
  fill_reach(p, list_radius, p.size(), reach);
  DensityWorkspace<2> work;
  density_loop<Cubic2, 2>(p, p.size(), list, reach, box, scheme, work);
  for (std::uint32_t i : interior) {
    ASSERT_TRUE(close_rel(p.div_v[i], -2.0 * eps, 1e-9, "div v of the homologous flow"));
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.x[i] = centre + (1.0 - eps * dt) * (p.x[i] - centre);

  DensityOptions options;
  options.dt_since_previous = dt;
  options.only = interior;
  const auto sums_per_particle = [&](ParticleSet<2> q) {
    const DensityReport report =
        density_loop<Cubic2, 2>(q, q.size(), list, reach, box, scheme, work, options);
    EXPECT_TRUE(report.complete());
    for (std::uint32_t i : interior) {
      EXPECT_TRUE(close_rel(q.h[i] * std::sqrt(q.rho[i] / q.m[i]), eta, 1e-6, "converged h"));
    }
    return static_cast<double>(report.iterations) / static_cast<double>(interior.size());
  };
  EXPECT_EQ(sums_per_particle(p), 1.0);
  ParticleSet<2> unpredicted = p;
  unpredicted.div_v.assign(p.size(), 0.0);  // predicted_h then returns the previous h
  EXPECT_GE(sums_per_particle(unpredicted), 2.0);
}

TEST(Density, OnlyActiveParticlesAreUpdatedButGhostsContribute) {
  ParticleSet<1> p = lattice<1>(32, 1.0, 1.2);
  const Box<1> box = unit_box<1>(true);
  const std::size_t n_active = 10;
  for (std::size_t i = n_active; i < p.size(); ++i) p.rho[i] = -7.0;
  const NeighbourList list = brute_force_neighbours(p, box, 2.0);
  DensityWorkspace<1> work;
  const DensityReport report =
      density_loop<Cubic1, 1>(p, n_active, list, {}, box, scheme_with(SmoothingMode::fixed), work);
  EXPECT_EQ(report.updated, n_active);
  const double oracle = lattice_density<Cubic1>(p.m[0], 1.0 / 32, p.h[0]);
  for (std::size_t i = 0; i < n_active; ++i) {
    EXPECT_TRUE(close_rel(p.rho[i], oracle, 1e-12, "active density with ghost neighbours"));
  }
  for (std::size_t i = n_active; i < p.size(); ++i) EXPECT_EQ(p.rho[i], -7.0);
}

TEST(Density, RejectsInconsistentInputs) {
  ParticleSet<1> p = lattice<1>(8, 1.0, 1.2);
  const Box<1> box = unit_box<1>(true);
  const NeighbourList list = brute_force_neighbours(p, box, 2.0);
  DensityWorkspace<1> work;
  const Scheme s;
  const auto run = [&](std::size_t n_active, std::span<const double> reach,
                       const DensityOptions& options) {
    return density_loop<Cubic1, 1>(p, n_active, list, reach, box, s, work, options);
  };
  EXPECT_THROW(run(9, {}, {}), std::invalid_argument);
  const std::vector<double> short_reach(3, 1.0);
  EXPECT_THROW(run(8, short_reach, {}), std::invalid_argument);
  const std::vector<std::uint32_t> ghost{5};
  DensityOptions options;
  options.only = ghost;
  EXPECT_THROW(run(4, {}, options), std::invalid_argument);
}

TEST(Density, RuntimeDispatchMatchesTemplatedLoopForEveryKernel) {
  for (const KernelType type : all_kernel_types) {
    Scheme s;
    s.kernel = type;
    s.eta = default_eta_of(type);
    ParticleSet<3> p = jittered<3>(6, s.eta, 0.3, 0.2, 0.5, 11);
    ParticleSet<3> q = p;
    const Box<3> box = unit_box<3>(true);
    const NeighbourList list = brute_force_neighbours(p, box, 2.0 * support_of(type));
    DensityWorkspace<3> work;
    with_kernel<3>(type, [&]<typename K>() {
      density_loop<K, 3>(p, p.size(), list, {}, box, s, work);
      return 0;
    });
    compute_density(q, q.size(), list, {}, box, s, work);
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p.rho[i], q.rho[i]) << to_string(type) << " particle " << i;
      ASSERT_EQ(p.h[i], q.h[i]) << to_string(type) << " particle " << i;
    }
  }
}

}  // namespace
}  // namespace shockbench::solver
