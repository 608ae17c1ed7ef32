#pragma once
// Accuracy gates (verification/gates.yaml): physical bounds on what a run measures against the
// exact solution. Each gate is one ctest test (label accuracy); a failing gate prints its case,
// variant, resolution, field, norm, measured value and bound.
//
// A gate names the runs it needs (case, dim, variant, resolution or a ladder of them) and the
// quantity it bounds:
//   norm         a norm (L1, L2, Linf) of a field with a weighting and profile
//   order        the fitted convergence order of such a norm over the ladder
//   metric       a figure of metrics.json (e.g. shock_radius_error), optionally its |value|
//   conservation the worst relative error of mass, momentum or energy over the run
//   norm_ratio   a norm divided by the same norm of another run (ratio_dim, ratio_resolution)
//   metric_ratio a metric divided by the same metric of another run (ratio_resolution; ratio_dim
//                defaults to dim), both as |value| when `absolute`: e.g. "the angle error at 200
//                is at most that at 100" (max 1)
// and a bound, `max` or `min`, with a one-line reason (the value measured when it was set and
// the margin).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <shockbench/verification/run/case_run.hpp>

namespace shockbench::verification {

struct Gate {
  std::string id;
  std::string case_name, variant = "standard";
  int dim = 1;
  std::vector<double> resolutions;  // one for most quantities, the ladder for `order`
  std::string quantity;             // norm, order, metric, conservation, norm_ratio, metric_ratio
  std::string field = "rho", norm = "L1", weighting = "particle", profile = "particles";
  std::string metric;  // metric: a metrics.json key; conservation: mass, momentum, energy
  bool absolute = false;
  int ratio_dim = 0;
  double ratio_resolution = 0.0;
  std::string bound;  // "max" or "min"
  double threshold = 0.0;
  std::string reason;
  // The gate's quantity when it was set, and the commit it was measured on: the evidence behind
  // the bound, kept apart from the reason so that the reason stays a sentence.
  std::optional<double> measured;
  std::string commit;
  std::vector<std::string> overrides;  // --set assignments for its runs
  // `label: slow`: the gate's runs take minutes, so its ctest test carries the slow label
  // (not run by CI) instead of accuracy.
  bool slow = false;
  // `ranks: K` (slow gates only): its ctest test makes the run under `mpiexec -n K`, decomposed;
  // a suite makes it as any other run (the same answer, docs/architecture.md "MPI").
  int ranks = 1;
};

struct GateResult {
  double value = 0.0;
  bool pass = false;
  std::string message;  // case, variant, resolution, field, norm, value, bound
};

// Parses gates.yaml text; throws ParameterError naming the file, the gate and the key.
std::vector<Gate> parse_gates(const std::string& text, const std::string& source);
// The gates compiled into the program.
std::vector<Gate> embedded_gates();

// Runs (or reuses, through `run`) what a gate needs and judges it.
using RunProvider = std::function<RunOutcome(const CaseRequest&)>;
GateResult evaluate_gate(const Gate& gate, const RunProvider& run);

}  // namespace shockbench::verification
