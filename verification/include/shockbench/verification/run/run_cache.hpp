#pragma once
// Runs reused across processes: gates that need the same run (ctest starts each gate in its own
// process) find it in a cache folder instead of running it again. An entry is valid only for the
// same request and the same program binary (its size and modification time), so a rebuild of
// the code never reuses an old result.

#include <filesystem>
#include <string>

#include <shockbench/verification/run/case_run.hpp>

namespace shockbench::verification {

class RunCache {
 public:
  RunCache(std::filesystem::path root, CaseLibrary library);
  // The outcome of `request`, run now or read back from the cache.
  RunOutcome get(const CaseRequest& request);

 private:
  std::filesystem::path root_;
  CaseLibrary library_;
  std::string stamp_;  // identifies the running binary
};

// Whether a folder holds a finished, successful run of the configuration with this hash (its
// run.json, errors.json and metrics.json): what --resume and the slow MPI gates keep.
bool finished_run_matches(const std::filesystem::path& folder, const std::string& hash);

// Rebuilds an outcome from a run folder (run.json, errors.json, metrics.json).
RunOutcome read_run_folder(const std::filesystem::path& folder);

}  // namespace shockbench::verification
