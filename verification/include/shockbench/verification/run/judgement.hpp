#pragma once
// Particles judged against a problem's exact solution: the one code path behind `run` (the final
// particles of its simulation) and `judge` (the particles of any code's snapshot), so that the
// same particles give the same error rows and metrics, bit for bit, whichever command read them.

#include <cstddef>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/norms/errors_file.hpp>
#include <shockbench/verification/norms/exact_solution.hpp>
#include <shockbench/verification/problems/problem.hpp>

namespace shockbench::verification {

struct Judgement {
  SampledExact sampled;          // the exact solution at the particles
  std::vector<ErrorRow> errors;  // the rows of errors.json
  nlohmann::json metrics;        // the contents of metrics.json
};

// The first n particles at time t: the exact solution sampled at them, the error rows of every
// field (both weightings, masks and windows of `metrics`, binned profiles in 2D and 3D) and the
// problem's metrics. `base` carries case, variant, resolution, time, steps and wall_s of the rows.
template <int Dim>
Judgement judge_particles(const Problem& problem, const ExactSolution& exact,
                          const solver::ParticleSet<Dim>& particles, std::size_t n, double t,
                          const MetricsSpec& metrics, const ErrorRow& base);

// Adds /Reference (the exact solution at the particles, with its jumps) to `snapshot`.
void write_reference(const SampledExact& sampled, const ExactSolution& exact, double t,
                     const std::filesystem::path& snapshot);

// exact.csv: the exact profile on a fine grid over the particles' coordinates, for plots.
void write_exact_profile(const SampledExact& sampled, const ExactSolution& exact, double t,
                         bool radial, const std::filesystem::path& file);

extern template Judgement judge_particles<1>(const Problem&, const ExactSolution&,
                                             const solver::ParticleSet<1>&, std::size_t, double,
                                             const MetricsSpec&, const ErrorRow&);
extern template Judgement judge_particles<2>(const Problem&, const ExactSolution&,
                                             const solver::ParticleSet<2>&, std::size_t, double,
                                             const MetricsSpec&, const ErrorRow&);
extern template Judgement judge_particles<3>(const Problem&, const ExactSolution&,
                                             const solver::ParticleSet<3>&, std::size_t, double,
                                             const MetricsSpec&, const ErrorRow&);

}  // namespace shockbench::verification
