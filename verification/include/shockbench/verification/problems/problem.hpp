#pragma once
// One benchmark problem, the value of Case:problem, behind one interface: the dimensions it runs
// in, an upper estimate of its particle count, its initial state and boundaries from the case's
// parameters, its exact solution if it has one, and its metrics. prepare_case and run_case know
// a problem only through this interface; the table of problems is problem_registry.hpp. Each
// function runs once per run, so the virtual calls cost nothing measurable.
//
// The per-dimension functions come in three overloads (Dim = 1, 2, 3) so that each stays a
// virtual function of concrete types; a problem overrides those of the dimensions it runs in,
// and any_dimension_problem.hpp turns a problem's templates into all three.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/norms/exact_solution.hpp>

namespace shockbench::verification {

struct CaseSettings;
struct MetricsSpec;

// A feature of the exact solution that a problem's metrics read (a shock, a contact, a
// rarefaction's tail) and its position in the profile coordinate at one time.
struct MetricFeature {
  std::string name;  // "the shock", "the contact", "the rarefaction tail"
  double position = 0.0;
};

struct SampledExact;
template <int Dim>
struct PreparedCase;

class Problem {
 public:
  virtual ~Problem() = default;

  // The value of Case:problem that selects it.
  virtual std::string name() const = 0;
  // The dimensions it runs in, ascending.
  virtual std::vector<int> dimensions() const = 0;

  // An upper estimate of the particle count from the parameters alone, for the memory check
  // before anything is allocated; `p` is a copy, so reading it marks nothing as used.
  virtual double particle_estimate(ParameterSet p, const CaseSettings& settings) const = 0;

  // The initial particles, read from prepared.parameters (which validates every key read);
  // prepared.settings and prepared.regularization are set. The defaults throw ParameterError:
  // the problem does not run in that dimension.
  virtual solver::InitialConditions<1> initial_state(PreparedCase<1>& prepared) const;
  virtual solver::InitialConditions<2> initial_state(PreparedCase<2>& prepared) const;
  virtual solver::InitialConditions<3> initial_state(PreparedCase<3>& prepared) const;

  // The boundaries of the run, after initial_state; the defaults are the box's faces as the
  // initial state gives them (walls, periodic or open faces, no inflow, outflow or body).
  virtual solver::BoundarySpec<1> boundaries(PreparedCase<1>& prepared) const;
  virtual solver::BoundarySpec<2> boundaries(PreparedCase<2>& prepared) const;
  virtual solver::BoundarySpec<3> boundaries(PreparedCase<3>& prepared) const;

  // The exact solution the run is judged against; the defaults have none. Reads a copy of the
  // parameters, so it may be called at any time after prepare_case.
  virtual std::optional<ExactSolution> exact_solution(const PreparedCase<1>& prepared) const;
  virtual std::optional<ExactSolution> exact_solution(const PreparedCase<2>& prepared) const;
  virtual std::optional<ExactSolution> exact_solution(const PreparedCase<3>& prepared) const;

  // The features of the exact solution at time t that metrics() reads, which the metrics
  // window must contain (check_metric_window, case_setup.hpp); the default has none.
  virtual std::vector<MetricFeature> metric_features(const ExactSolution& exact, double t,
                                                     const MetricsSpec& spec) const;

  // The metrics.json figures of a problem with an exact solution, from the final particles
  // sampled against it at time t; the default has none (an empty object).
  virtual nlohmann::json metrics(const SampledExact& sampled, const ExactSolution& exact, double t,
                                 const MetricsSpec& spec) const;

  // The metrics.json figures of a problem without an exact solution, from its final particles
  // (the first n_real are real); it may write files of its own into the run folder. The
  // defaults have none.
  virtual nlohmann::json particle_metrics(const PreparedCase<1>& prepared,
                                          const solver::ParticleSet<1>& particles,
                                          std::size_t n_real,
                                          const std::filesystem::path& folder) const;
  virtual nlohmann::json particle_metrics(const PreparedCase<2>& prepared,
                                          const solver::ParticleSet<2>& particles,
                                          std::size_t n_real,
                                          const std::filesystem::path& folder) const;
  virtual nlohmann::json particle_metrics(const PreparedCase<3>& prepared,
                                          const solver::ParticleSet<3>& particles,
                                          std::size_t n_real,
                                          const std::filesystem::path& folder) const;
};

}  // namespace shockbench::verification
