#pragma once
// Regression gates (label regression): a few small runs whose figures are stored in
// verification/golden/<run>.json and must come out the same to a tight tolerance. They catch
// an unintended change anywhere in the solver; they say nothing about accuracy (that is the
// accuracy gates' job, against exact solutions), so the two are never the same test. The stored
// values are regenerated only on purpose: `shockbench verify --update-golden`.
//
// Every golden run is made with one thread, so the sums are taken in one order and the figures
// repeat to round-off on the same build.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/verification/run/case_run.hpp>

namespace shockbench::verification {

// The golden runs: small Sod, Sedov and Noh runs with several variants (seconds in all).
std::vector<CaseRequest> golden_requests();

// The figures of a run that are stored: every error norm, the case metrics, the mass and energy
// errors, steps and particles. Momentum errors (round-off noise near 1e-17) are not.
nlohmann::json golden_values(const CaseRequest& request, const RunOutcome& outcome);

struct GoldenDifference {
  std::string key;  // e.g. errors/rho/particle/particles/L1
  std::string stored, now;
};

// Numbers agree when |now - stored| <= rel_tol |stored| + abs_tol; integers and strings exactly;
// a key on one side only is a difference.
std::vector<GoldenDifference> compare_golden(const nlohmann::json& stored,
                                             const nlohmann::json& now, double rel_tol = 1e-9,
                                             double abs_tol = 1e-14);

// <dir>/<run folder name>.json
std::filesystem::path golden_file(const std::filesystem::path& dir, const CaseRequest& request);

}  // namespace shockbench::verification
