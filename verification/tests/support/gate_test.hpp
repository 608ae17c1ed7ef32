#pragma once
// One ctest test per gate of verification/gates.yaml (gates_accuracy.cpp instantiates the
// accuracy-labelled gates, gates_slow.cpp those marked `label: slow`). Runs are shared between
// gates, and between the two executables, through a cache in the build folder (run_cache.hpp).

#include <cctype>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/run/run_cache.hpp>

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

class AccuracyGate : public ::testing::TestWithParam<Gate> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(AccuracyGate);

TEST_P(AccuracyGate, HoldsAgainstTheExactSolution) {
  const Gate& gate = GetParam();
  RunCache cache("gate-runs", CaseLibrary::embedded());
  const GateResult result = evaluate_gate(gate, [&](const CaseRequest& r) { return cache.get(r); });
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
