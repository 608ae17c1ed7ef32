#pragma once
// One ctest test per gate of verification/gates.yaml (gates_accuracy.cpp instantiates the
// accuracy-labelled gates, gates_slow.cpp those marked `label: slow`). Runs are shared between
// gates, and between the two executables, through a cache in the build folder (run_cache.hpp).

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/run/run_cache.hpp>
#include <shockbench/verification/suite/suite_plan.hpp>

namespace shockbench::verification {

inline std::vector<Gate> gates_labelled(bool slow) {
  std::vector<Gate> out;
  for (const Gate& g : embedded_gates()) {
    if (g.slow == slow) out.push_back(g);
  }
  return out;
}

// ctest shows a test's parameter: the gate's id, not its bytes.
inline void PrintTo(const Gate& gate, std::ostream* os) {
  *os << gate.id;
}

// A gate with `ranks: K`: its runs made by `mpiexec -n K shockbench run` into the build folder.
inline RunOutcome run_on_ranks([[maybe_unused]] const CaseRequest& r, [[maybe_unused]] int ranks) {
#if defined(SHOCKBENCH_MPIEXEC) && defined(SHOCKBENCH_EXE)
  const std::filesystem::path out = std::filesystem::absolute("gate-runs-mpi");
  std::string command = std::string(SHOCKBENCH_MPIEXEC) + " --allow-run-as-root --oversubscribe"
                        + " -n " + std::to_string(ranks) + " " + SHOCKBENCH_EXE + " run "
                        + r.case_name + " --dim " + std::to_string(r.dim) + " --resolution "
                        + exact_text(r.resolution) + " --variant " + r.variant
                        + " --threads 1 --quiet --no-snapshots --out " + out.string();
  for (const auto& s : r.overrides) command += " --set '" + s + "'";
  const std::filesystem::path folder =
      out / run_folder_name(r.case_name, r.dim, r.variant, r.resolution);
  // The gates of one run share it, as the cache shares serial runs: kept while its
  // configuration is the same.
  if (finished_run_matches(folder, configuration_hash(CaseLibrary::embedded(), r)))
    return read_run_folder(folder);
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("the run on " + std::to_string(ranks) + " ranks failed: " + command);
  return read_run_folder(folder);
#else
  throw std::runtime_error("this build has no MPI (SHOCKBENCH_MPI=OFF)");
#endif
}

class AccuracyGate : public ::testing::TestWithParam<Gate> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(AccuracyGate);

TEST_P(AccuracyGate, HoldsAgainstTheExactSolution) {
  const Gate& gate = GetParam();
  RunCache cache("gate-runs", CaseLibrary::embedded());
  const GateResult result = evaluate_gate(gate, [&](const CaseRequest& r) {
    return gate.ranks > 1 ? run_on_ranks(r, gate.ranks) : cache.get(r);
  });
  std::cout << result.message << "\n  reason: " << gate.reason << "\n";
  if (gate.measured) {
    std::cout << "  measured when set: " << *gate.measured << " (commit " << gate.commit << ")\n";
  }
  EXPECT_TRUE(result.pass) << result.message << "\n  reason: " << gate.reason;
}

inline std::string gate_name(const ::testing::TestParamInfo<Gate>& info) {
  std::string name = info.param.id;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

}  // namespace shockbench::verification
