#pragma once
// One run of a case: set up, integrate to the end time with snapshots, judge against the exact
// solution, and write the run folder (docs/output-files.md). Bad input throws ParameterError
// before any file is written; a run that fails (NaN, negative energy, ...) is reported in the
// outcome and in run.json with status "failed", never as a crash.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/norms/errors_file.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::verification {

struct RunOptions {
  std::filesystem::path out_root = "out";
  bool quiet = false;     // no progress line
  int threads = 0;        // OpenMP threads; 0 leaves the default
  bool snapshots = true;  // write HDF5 snapshots (the last one always, with /Reference)
  // Continue an interrupted run of the same configuration from the last complete snapshot in
  // its folder (docs/output-files.md, "Restarts"); the outputs equal the uninterrupted run's.
  bool restart = false;
  // The ranks that make the run together, decomposed (default: the world's).
  const solver::Communicator* comm = nullptr;
};

// A run that one rank must make alone (Regularized SPH, open faces, bodies): thrown on every
// rank of a decomposed run before anything is written.
struct NotDecomposedError : ParameterError {
  using ParameterError::ParameterError;
};

struct RunOutcome {
  bool ok = false;
  std::string error;  // what stopped a failed run
  std::filesystem::path folder;
  std::vector<ErrorRow> errors;
  nlohmann::json run;      // the contents of run.json
  nlohmann::json metrics;  // the contents of metrics.json
  std::string summary;     // one screen for a person
};

// The folder name of a run: <case>-<dim>d-<variant>-n<resolution>.
std::string run_folder_name(const std::string& case_name, int dim, const std::string& variant,
                            double resolution);

RunOutcome run_case(const CaseLibrary& library, const CaseRequest& request,
                    const RunOptions& options);

}  // namespace shockbench::verification
