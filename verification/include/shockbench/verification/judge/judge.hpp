#pragma once
// `shockbench judge`: any SPH code's snapshots judged against a case's exact solution by the code
// path `run` judges its own particles with (run/judgement.hpp): the same error rows, metrics,
// convergence fits over several resolutions and gates. The exact solution's parameters, masks and
// windows come from the case file (and --set); the time and gamma from each file.
//
// Keys judge reads besides the case's (all by --set):
//   Snapshot:time    the time of files that hold none (text columns, initial conditions)
//   Snapshot:eta     h = eta (m/rho)^(1/d), to derive a missing density or smoothing length
//   Snapshot:origin  subtracted from every position: where the case's origin lies in the file's
//                    coordinates (a blast at the centre of a box [0, L)^d: [L/2, L/2, L/2])

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/norms/exact_solution.hpp>
#include <shockbench/verification/run/case_run.hpp>
#include <shockbench/verification/snapshots/particle_table.hpp>
#include <shockbench/verification/suite/suite_plan.hpp>
#include <shockbench/verification/suite/suite_results.hpp>

namespace shockbench::verification {

struct JudgeRequest {
  std::vector<std::filesystem::path> snapshots;
  std::string case_name;
  int dim = 0;  // 0: the snapshots' own
  std::vector<std::string> overrides;
  std::optional<SnapshotFormat> format;  // nothing: detected per file
  // The resolution label of each snapshot, for gates and the errors rows; empty: the file's own
  // (ShockBench snapshots), else its particle count.
  std::vector<double> resolutions;
};

struct JudgedSnapshot {
  ParticleTable table;  // as read and completed
  double time = 0.0, gamma = 0.0;
  ProfileCoordinate profile = ProfileCoordinate::x;
  PlannedRun run;      // case, dim, resolution label, variant; folder under OUT/runs/
  RunOutcome outcome;  // errors, metrics, the run folder's run.json
  SampledExact sampled;
  std::optional<ExactSolution> exact;
};

struct JudgeResult {
  std::string case_name;
  int dim = 1;
  std::vector<JudgedSnapshot> snapshots;
  SuitePlan plan;                    // one planned run per snapshot, and the gates judged
  std::vector<RunOutcome> outcomes;  // the snapshots' outcomes, in plan order
  std::vector<SuiteFit> fits;        // over snapshots of one variant at different spacings
  std::vector<SuiteGate> gates;
  std::size_t gates_of_other_cases = 0;  // gates of the file for another case or dimension
};

// Reads and judges every snapshot, fits convergence over them and judges the gates that name the
// case in the snapshots' dimension (`gates` may be null). Throws ParameterError (bad input: a
// file, option or key, named in one line) before anything is written.
JudgeResult judge_snapshots(const CaseLibrary& library, const JudgeRequest& request,
                            const std::vector<Gate>* gates);

// What judge_snapshots does once the files are read, on tables already in memory (another
// program's arrays, table_from_columns), in order; request.snapshots and format are not used.
JudgeResult judge_tables(const CaseLibrary& library, const JudgeRequest& request,
                         std::vector<ParticleTable> tables, const std::vector<Gate>* gates);

// The screen summary: per snapshot its reading, norms and metrics; the fits.
std::string judge_summary(const JudgeResult& result);

// OUT/errors.csv, errors.json (every snapshot's rows), metrics.json (one entry per snapshot),
// results.json (the suite layout: runs, convergence, gates) and OUT/runs/<folder>/ per snapshot
// (run.json, errors, metrics, exact.csv; with `snapshots`, snapshot_0000.h5 in ShockBench's
// layout with /Reference, for the report). Every file is written atomically.
void write_judgement(const JudgeResult& result, const std::filesystem::path& out,
                     const std::string& started, double wall_s, bool snapshots);

}  // namespace shockbench::verification
