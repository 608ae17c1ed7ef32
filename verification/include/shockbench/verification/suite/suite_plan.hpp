#pragma once
// Which runs a verification suite makes (`shockbench verify`, `shockbench compare`).
//
//   quick  each case in each of its dimensions over its `quick_<d>d` ladder, variant standard
//          (or the variants asked for): CI-sized
//   full   every `ladder_<d>d` resolution of every case with every variant
//
// To these come the runs the suite's gates need (a gate belongs to a suite when its case is
// selected and, if variants are named, its variant; the quick suite leaves out gates labelled
// slow), so that every gate of the suite is judged on runs of the suite. Runs are listed once each,
// coarse to fine within a case, dimension and variant.

#include <string>
#include <vector>

#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::verification {

enum class SuiteKind { quick, full };
// "quick" or "full"; throws ParameterError naming the allowed values.
SuiteKind parse_suite_kind(const std::string& text);
const char* to_string(SuiteKind kind);

struct SuiteSelection {
  SuiteKind kind = SuiteKind::quick;
  // Cases by name, optionally with a dimension ("sod", "sod:3"); empty: every case.
  std::vector<std::string> cases;
  // Variants by name; empty: standard for quick, every variant for full.
  std::vector<std::string> variants;
};

struct PlannedRun {
  CaseRequest request;  // dim and resolution resolved, never 0
  std::string folder;   // the run's folder under <suite>/runs/
  // Convergence is fitted over these: the ladder's runs and the gates' runs without overrides.
  bool on_ladder = false;
  // Relative work (particles x steps, estimated as particles x resolution x end time); 0 until
  // estimated (estimate_costs).
  double cost = 0.0;
};

struct SuitePlan {
  std::vector<PlannedRun> runs;
  std::vector<Gate> gates;
};

// Throws ParameterError for an unknown case, dimension or variant (naming the allowed ones).
SuitePlan plan_suite(const CaseLibrary& library, const SuiteSelection& selection,
                     const std::vector<Gate>& all_gates);

// Fills in every run's cost from its preview (this prepares each run's initial conditions once).
void estimate_costs(const CaseLibrary& library, SuitePlan& plan);

// The folder of a request inside a suite: run_folder_name(), plus a short hash of the
// overrides when there are any (so a gate's run with --set never collides with the plain one).
std::string suite_folder_name(const CaseRequest& request);

// A run resolved without running it: the configuration hash its run.json will carry
// (ParameterSet::hash of the resolved parameters, what `--resume` compares) and its size, for
// time estimates. Throws ParameterError for bad input, as the run itself would.
struct RunPreview {
  std::string configuration_hash;
  std::size_t particles = 0;
  double end_time = 0.0;
};
RunPreview preview_run(const CaseLibrary& library, const CaseRequest& request);
std::string configuration_hash(const CaseLibrary& library, const CaseRequest& request);

}  // namespace shockbench::verification
