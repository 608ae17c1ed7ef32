#pragma once
// From a case file, a variant and the command line to everything a run needs: the initial
// particles and boundaries, the scheme, the end time and the metrics, with the problem
// (problem.hpp) that set them up and that gives the exact solution and the problem's metrics.
// All reading goes through one ParameterSet, so every key is validated where it is read and an
// unknown key is an error naming its file before anything is written.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/regularization/regularization_driver.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/norms/error_norms.hpp>
#include <shockbench/verification/norms/exact_solution.hpp>
#include <shockbench/verification/problems/problem.hpp>

namespace shockbench::verification {

struct CaseRequest {
  std::string case_name;
  int dim = 0;              // 0: the case's first dimension
  double resolution = 0.0;  // 0: the case's default
  std::string variant = "standard";
  std::vector<std::string> overrides;  // "Section:key=value"
};

// The case as read: problem-independent settings.
struct CaseSettings {
  std::string case_name, problem, variant, variant_description, description;
  int dim = 1;
  double resolution = 0.0;
  double end_time = 0.0;
  int snapshots = 1;
  solver::Scheme scheme;
  solver::SimulationOptions options;
  MetricsSpec metrics;
};

template <int Dim>
struct PreparedCase {
  CaseSettings settings;
  solver::InitialConditions<Dim> initial;
  // Regularized SPH: set when the Regularization section enables it (case_regularization.hpp).
  std::optional<solver::RegularizationPlan<Dim>> regularization;
  solver::BoundarySpec<Dim> boundary;      // initial.boundary, plus open faces and bodies if any
  std::shared_ptr<const Problem> problem;  // Case:problem's entry of problem_registry.hpp
  ParameterSet parameters;                 // the resolved configuration, every key read
};

// How far inside the metrics window a feature must lie at the end time, as a fraction of the
// window's width on each side: unlike a count of smoothing lengths it does not depend on the
// resolution, so a case passes or fails on every rung of its ladders alike.
inline constexpr double kFeatureMarginFraction = 0.02;

// What the message of check_metric_window names: the window's key and where it was given, the
// end time with the key that set it, and the gas.
struct MetricWindowContext {
  std::string window_key;     // "Metrics:r_window"
  std::string window_source;  // "sedov.yaml", "--set"
  std::string end_time_key;   // "Case:end_time_3d"
  double end_time = 0.0;
  double gamma = 0.0;
};

// Throws ParameterError, in one line naming the window and the feature, if a feature lies
// outside the window narrowed by the margin on each side; a radial window's lower edge at
// r <= 0 is no edge (r is never below it) and narrows nothing.
void check_metric_window(const std::vector<MetricFeature>& features, const MetricsSpec& spec,
                         const MetricWindowContext& context);

// The dimension a request runs in (the case's first if the request says 0); throws
// ParameterError if the case does not offer it.
int resolve_dimension(const CaseLibrary& library, const CaseRequest& request);

// Reads and validates everything; throws ParameterError (bad input) naming file, key and range.
template <int Dim>
PreparedCase<Dim> prepare_case(const CaseLibrary& library, const CaseRequest& request);

// The case as `judge` reads it, for particles that come from a snapshot: the problem, the
// settings its exact solution and metrics read (request.resolution is the snapshot's label, gamma
// InitialConditions:gamma) and no initial state, boundaries or scheme. Every key of the case file
// is allowed (judge reads few of them); the caller reads its own keys and then calls
// parameters.check_all_used(), which refuses a --set key that is neither in the case file nor
// read. Throws ParameterError naming file, key and range.
template <int Dim>
PreparedCase<Dim> prepare_judgement(const CaseLibrary& library, const CaseRequest& request);

// Resolution ladder of a case in a dimension: "ladder" or "quick".
std::vector<double> resolution_ladder(const CaseLibrary& library, const std::string& case_name,
                                      int dim, const std::string& kind);

}  // namespace shockbench::verification
