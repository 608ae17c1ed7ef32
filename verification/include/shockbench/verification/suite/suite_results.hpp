#pragma once
// What a suite found: its gates judged on its own runs, the convergence fits over its ladders,
// the summary table a person reads, and results.json (docs/output-files.md) for the report and
// for tools.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/verification/norms/convergence_fit.hpp>
#include <shockbench/verification/suite/suite_plan.hpp>

namespace shockbench::verification {

struct SuiteGate {
  Gate gate;
  GateResult result;  // value, pass, message
  std::string error;  // why it could not be judged (a run failed); then pass is false
  std::string mask;   // the mask of the norm it reads, as the errors file names it
};

// Judges every gate of the plan on the outcomes (in plan order). A gate whose run failed fails,
// with the run's error.
std::vector<SuiteGate> judge_gates(const SuitePlan& plan, const std::vector<RunOutcome>& outcomes);

struct SuiteFit {
  std::string case_name, variant, field, weighting, profile, norm = "L1";
  int dim = 1;
  std::vector<double> resolution, h, error;  // coarse to fine
  ConvergenceFit fit;
};

// One fit per case, dimension, variant, field, weighting and profile over the ladder runs that
// finished (at least two, with positive errors).
std::vector<SuiteFit> fit_suite(const SuitePlan& plan, const std::vector<RunOutcome>& outcomes);

struct SuiteHeader {
  std::string suite;    // quick, full, compare
  std::string started;  // ISO 8601, UTC
  double wall_s = 0.0;
  std::vector<std::string> variants;
};

nlohmann::json results_json(const SuiteHeader& header, const SuitePlan& plan,
                            const std::vector<RunOutcome>& outcomes,
                            const std::vector<SuiteGate>& gates, const std::vector<SuiteFit>& fits);

// The table printed at the end of a suite: case, variant, resolution, field, norm, value,
// bound, PASS/FAIL, one row per gate, failures first; then the runs that failed.
std::string gate_table(const std::vector<SuiteGate>& gates, const SuitePlan& plan,
                       const std::vector<RunOutcome>& outcomes);

}  // namespace shockbench::verification
