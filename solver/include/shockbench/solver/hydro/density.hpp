#pragma once
// The density pass: summation density with the self-contribution (docs/method.md sec. 1.2), the
// smoothing length (fixed, or grad-h adaptive, see smoothing_length.hpp), Omega, div v, |curl v|
// and a backward-difference d(div v)/dt, for active particles i < n_active. Particles at or beyond
// n_active are ghosts: they take part as neighbours j (x, v, m are read) but are not updated; the
// caller copies their fields from their parents afterwards.
//
// Neighbour reach. `reach[i]` is the radius around particle i within which list.of(i) is
// complete (a list built with the rule |x_ij| < s max(h_i, h_j) at smoothing lengths h_old gives
// reach[i] = s h_old[i]; build it with a skin, s > support). The pass never uses h_i with
// support h_i > reach[i]. If the converged h of a particle would need more, the particle is
// reported in DensityReport::out_of_reach and only its h is changed (to an estimate of the h
// needed, larger than the list allows); its other fields are left as they were. The caller then
// rebuilds the list from the current h with a skin and calls again with options.only =
// report.out_of_reach (not all particles: that would reset d(div v)/dt of the converged ones).
// An empty `reach` means the list is complete for any h.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/pair_density.hpp>
#include <shockbench/solver/hydro/smoothing_length.hpp>
#include <shockbench/solver/neighbours/minimum_image.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

struct DensityOptions {
  // Time since the previous density pass; > 0: ddiv_v_dt = (div_v new - div_v old)/dt, else 0.
  double dt_since_previous = 0.0;
  // Active particles to update; empty: all i < n_active.
  std::span<const std::uint32_t> only{};
  // Per particle (indexed like the particles, n_active entries), the time since its own previous
  // density pass, in place of dt_since_previous (individual time steps); empty: not used.
  std::span<const double> dt_each{};
};

struct DensityReport {
  std::vector<std::uint32_t> out_of_reach;  // increasing; rebuild the list and call again
  std::size_t updated = 0;                  // particles whose fields were set
  std::size_t unconverged = 0;  // hit h_max_iterations (fields set from the last iterate)
  std::size_t iterations = 0;   // density sums evaluated, all particles
  std::size_t bisections = 0;   // bisection fallbacks, all particles
  int max_iterations = 0;       // largest per particle
  bool complete() const { return out_of_reach.empty(); }
};

// Scratch of the density pass, reused between calls (one neighbour cache per thread).
template <int Dim>
struct DensityWorkspace {
  std::vector<NeighbourCache<Dim>> cache;
  std::vector<SmoothingStatus> status;
};

// density_loop for one separation type (MinimumImage, or PlainSeparation without periodic
// directions).
template <typename K, int Dim, typename Separation>
DensityReport density_sweep(ParticleSet<Dim>& particles, std::size_t n_active,
                            const NeighbourList& list, std::span<const double> reach,
                            const Scheme& scheme, DensityWorkspace<Dim>& work,
                            const DensityOptions& options, const Separation& separation) {
  if (n_active > particles.size() || list.particles() < n_active) {
    throw std::invalid_argument("density: n_active must not exceed the particles or the list");
  }
  if (!reach.empty() && reach.size() < n_active) {
    throw std::invalid_argument("density: reach must be empty or hold every active particle");
  }
  for (std::uint32_t i : options.only) {
    if (i >= n_active) throw std::invalid_argument("density: options.only names a ghost");
  }
  const bool all = options.only.empty();
  const auto count = static_cast<std::ptrdiff_t>(all ? n_active : options.only.size());
  const bool adaptive = scheme.smoothing == SmoothingMode::adaptive;
  // Symmetric pair kernels (stepwise levels): the sums run over every listed neighbour within
  // support max(h_i, h_j), which a list by the max rule holds (h does not change in this mode).
  const bool pair = scheme.pair_kernel != PairKernel::own;
  const double inf = std::numeric_limits<double>::infinity();
  work.cache.resize(static_cast<std::size_t>(omp_get_max_threads()));
  work.status.resize(n_active);

  const Vec<Dim>* x = particles.x.data();
  const Vec<Dim>* v = particles.v.data();
  const double* m = particles.m.data();
  DensityReport report;
  std::size_t updated = 0, unconverged = 0, iterations = 0, bisections = 0;
  int max_iterations = 0;
#pragma omp parallel reduction(+ : updated, unconverged, iterations, bisections) \
    reduction(max : max_iterations)
  {
    NeighbourCache<Dim>& cache = work.cache[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const std::size_t i = all ? static_cast<std::size_t>(k) : options.only[k];
      const double reach_i = reach.empty() ? inf : reach[i];
      const double h_max = reach_i / K::support;
      const auto neighbours = list.of(i);
      const double dt_previous =
          options.dt_each.empty() ? options.dt_since_previous : options.dt_each[i];
      if (pair) {
        const DensitySums<Dim> sums =
            pair_density_sums<K, Dim>(particles, i, neighbours, separation, scheme.pair_kernel);
        work.status[i] = SmoothingStatus::converged;
        ++iterations;
        max_iterations = std::max(max_iterations, 1);
        ++updated;
        const double div_v = sums.div_v(1.0);
        particles.rho[i] = sums.rho;
        particles.omega[i] = 1.0;
        particles.ddiv_v_dt[i] =
            dt_previous > 0.0 ? (div_v - particles.div_v[i]) / dt_previous : 0.0;
        particles.div_v[i] = div_v;
        particles.curl_v[i] = sums.curl_v(1.0);
        continue;
      }
      cache.fill(x[i], v[i], neighbours, x, v, m, reach_i * reach_i, separation);

      SmoothingSolution<Dim> sol;
      if (adaptive) {
        const double h_guess = predicted_h<Dim>(particles.h[i], particles.div_v[i],
                                                particles.ddiv_v_dt[i], dt_previous);
        sol = solve_smoothing_length<K, Dim>(cache, m[i], h_guess, h_max, scheme.eta,
                                             scheme.h_tolerance, scheme.h_max_iterations);
      } else if (particles.h[i] > h_max) {
        sol.h = particles.h[i];
        sol.status = SmoothingStatus::out_of_reach;
      } else {
        sol.h = particles.h[i];
        sol.sums = density_sums<K, Dim>(cache, m[i], sol.h);
        sol.iterations = 1;
        sol.status = SmoothingStatus::converged;
      }
      work.status[i] = sol.status;
      iterations += static_cast<std::size_t>(sol.iterations);
      bisections += static_cast<std::size_t>(sol.bisections);
      max_iterations = std::max(max_iterations, sol.iterations);
      if (sol.status == SmoothingStatus::out_of_reach) {
        particles.h[i] = sol.h;
        continue;
      }
      if (sol.status == SmoothingStatus::unconverged) ++unconverged;
      ++updated;
      const double omega = adaptive ? sol.sums.omega(sol.h) : 1.0;
      const double div_v = sol.sums.div_v(omega);
      particles.h[i] = sol.h;
      particles.rho[i] = sol.sums.rho;
      particles.omega[i] = omega;
      particles.ddiv_v_dt[i] = dt_previous > 0.0 ? (div_v - particles.div_v[i]) / dt_previous : 0.0;
      particles.div_v[i] = div_v;
      particles.curl_v[i] = sol.sums.curl_v(omega);
    }
  }
  report.updated = updated;
  report.unconverged = unconverged;
  report.iterations = iterations;
  report.bisections = bisections;
  report.max_iterations = max_iterations;
  const auto collect = [&](std::size_t i) {
    if (work.status[i] == SmoothingStatus::out_of_reach) {
      report.out_of_reach.push_back(static_cast<std::uint32_t>(i));
    }
  };
  if (all) {
    for (std::size_t i = 0; i < n_active; ++i) collect(i);
  } else {
    for (std::uint32_t i : options.only) collect(i);
  }
  return report;
}

template <typename K, int Dim>
DensityReport density_loop(ParticleSet<Dim>& particles, std::size_t n_active,
                           const NeighbourList& list, std::span<const double> reach,
                           const Box<Dim>& box, const Scheme& scheme, DensityWorkspace<Dim>& work,
                           const DensityOptions& options = {}) {
  return with_separation(box, [&](const auto& separation) {
    return density_sweep<K, Dim>(particles, n_active, list, reach, scheme, work, options,
                                 separation);
  });
}

// Run-time kernel dispatch of density_loop (instantiated for Dim = 1, 2, 3 in the library).
template <int Dim>
DensityReport compute_density(ParticleSet<Dim>& particles, std::size_t n_active,
                              const NeighbourList& list, std::span<const double> reach,
                              const Box<Dim>& box, const Scheme& scheme,
                              DensityWorkspace<Dim>& work, const DensityOptions& options = {});

// reach[i] = radius_factor h[i] for i < n (the reach of a list built with that factor).
template <int Dim>
void fill_reach(const ParticleSet<Dim>& particles, double radius_factor, std::size_t n,
                std::vector<double>& reach) {
  reach.resize(n);
  for (std::size_t i = 0; i < n; ++i) reach[i] = radius_factor * particles.h[i];
}

}  // namespace shockbench::solver
