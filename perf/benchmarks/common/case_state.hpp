#pragma once
// Benchmark states built the way `shockbench run` builds them (the case files and variants compiled
// into the verification library), so a benchmark of variant V times the scheme a run of V uses.
// The cold gas of the cases is at rest; a random velocity of a few times the cold sound speed is
// added so that about half the pairs approach and the viscosity branch runs in every pair loop.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::perf {

// The variants every per-variant benchmark runs (names of verification/variants.yaml).
inline const std::vector<std::string>& benchmark_variants() {
  static const std::vector<std::string> names{"standard", "monaghan92", "cullen-dehnen",
                                              "wendland-c4", "fixed-h"};
  return names;
}

// The 3D Sedov lattice of the speed targets: resolution 55 gives 55^3 = 166375 particles.
inline constexpr double kSedovResolution3D = 55.0;
// 2D Sedov (loops) and 2D Sod (step) lattices of ~1e5 and ~4e4 particles.
inline constexpr double kSedovResolution2D = 401.0;
inline constexpr double kSodResolution2D = 400.0;
inline constexpr int kSodTransverseRows2D = 64;
// Amplitude of the random velocity added to the case's state (code units; the cold Sedov gas has
// c = 0.0037, the Sod states c ~ 1).
inline constexpr double kSedovJitter = 0.01;
inline constexpr double kSodJitter = 0.05;

template <int Dim>
verification::PreparedCase<Dim> prepare_state(const std::string& case_name, double resolution,
                                              const std::string& variant,
                                              std::vector<std::string> overrides = {}) {
  verification::CaseRequest request;
  request.case_name = case_name;
  request.dim = Dim;
  request.resolution = resolution;
  request.variant = variant;
  request.overrides = std::move(overrides);
  verification::PreparedCase<Dim> prepared =
      verification::prepare_case<Dim>(verification::CaseLibrary::embedded(), request);
  const double jitter = case_name == "sod" ? kSodJitter : kSedovJitter;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (auto& v : prepared.initial.particles.v) {
    for (int k = 0; k < Dim; ++k) v[k] += jitter * unit(rng);
  }
  return prepared;
}

// Mean of the two-sided sod/sedov states has no simple form; what every density pass must keep is
// the partition of the volume: sum_i m_i / rho_i = the box volume (to the accuracy of SPH's
// summation density on a lattice: ~1e-3 for the smooth states here, a few 1e-3 at a shock).
template <int Dim>
double volume_error(const solver::ParticleSet<Dim>& p, std::size_t n, const solver::Box<Dim>& box) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += p.m[i] / p.rho[i];
  double volume = 1.0;
  for (int k = 0; k < Dim; ++k) volume *= box.hi[k] - box.lo[k];
  return std::abs(sum - volume) / volume;
}

}  // namespace shockbench::perf
