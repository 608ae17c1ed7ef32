#pragma once
// Error norms of a finished run against its exact solution; the problem's own metrics are its
// own (problem.hpp).

#include <vector>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/verification/norms/error_norms.hpp>
#include <shockbench/verification/norms/errors_file.hpp>
#include <shockbench/verification/norms/exact_solution.hpp>

namespace shockbench::verification {

// The exact solution sampled at the particles, in the profile coordinate.
struct SampledExact {
  std::vector<double> coordinate;                    // x, or r = |x|
  std::vector<double> rho, u, p, e;                  // exact
  std::vector<double> sph_rho, sph_u, sph_p, sph_e;  // the particles' (u: v_x or radial)
  std::vector<double> volume;                        // m / rho
  std::vector<double> h;
};

template <int Dim>
SampledExact sample_exact(const solver::ParticleSet<Dim>& particles, std::size_t n,
                          const ExactSolution& exact, double t, ProfileCoordinate coordinate);

// Rows for rho, u, p, e: particle norms with both weightings, and for Dim > 1 the norms of the
// profile binned in the coordinate. `base` carries case, variant, dim, resolution, time, steps,
// wall_s. Masks and windows from the metrics spec, named in each row's `mask`.
std::vector<ErrorRow> compute_error_rows(const SampledExact& s, int dim,
                                         const std::vector<double>& jumps,
                                         const MetricsSpec& metrics, const ErrorRow& base);

}  // namespace shockbench::verification
