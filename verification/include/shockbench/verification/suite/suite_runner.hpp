#pragma once
// Runs a suite's runs, each as its own `shockbench run` process: a run that crashes (a signal,
// an exception, a NaN) fails alone and the suite goes on; independent runs go side by side
// (`jobs`), sharing out the threads. Each run writes into a folder of its own under
// <out>/runs/.partial/ and is renamed into <out>/runs/<folder> when it ends, so a folder under
// runs/ is always a finished run: what `resume` relies on.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/verification/run/case_run.hpp>
#include <shockbench/verification/suite/suite_plan.hpp>

namespace shockbench::verification {

struct SuiteRunOptions {
  std::filesystem::path out;                      // the suite folder
  std::filesystem::path program;                  // the shockbench executable to run
  std::optional<std::filesystem::path> case_dir;  // --cases DIR for the runs, else the embedded
  int jobs = 1;                                   // runs at a time
  int threads = 0;                                // threads in all (0: the machine's cores)
  bool resume = false;    // keep finished runs with the same configuration hash
  bool snapshots = true;  // every snapshot, or only the final one
  // Under MPI, the ranks that share the suite: each takes the next run no rank has taken yet, the
  // costliest first, and rank 0 gathers every outcome.
  const solver::Communicator* comm = nullptr;
  // Ranks that make each run together, decomposed, in this process (a divisor of the rank
  // count; 1: every rank makes its own runs as child processes).
  int ranks_per_run = 1;
};

// How one run ended, for progress lines.
struct RunEvent {
  std::size_t index = 0, done = 0, total = 0;  // total is 0 under MPI: done counts this rank's
  int rank = -1;                               // the rank that ran it, when the suite is shared
  const PlannedRun* run = nullptr;
  const RunOutcome* outcome = nullptr;
  bool reused = false;     // kept from an earlier suite (--resume)
  double elapsed_s = 0.0;  // since the suite started
  double eta_s = -1.0;     // estimate of the time left; < 0 when unknown
};

// Runs (or reuses) every run of the plan, the costliest first; the outcomes are in plan order
// (on rank 0 all of them; on another rank its own, the rest left empty).
// Never throws for a failing run: its outcome has ok = false and the error. `on_event` is called
// (from one thread at a time) as each run ends.
std::vector<RunOutcome> run_suite(const CaseLibrary& library, const SuitePlan& plan,
                                  const SuiteRunOptions& options,
                                  const std::function<void(const RunEvent&)>& on_event = {});

}  // namespace shockbench::verification
