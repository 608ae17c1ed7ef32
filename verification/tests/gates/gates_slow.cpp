// The gates marked `label: slow` in verification/gates.yaml (runs of minutes; not run by CI),
// one ctest test each.

#include "support/gate_test.hpp"

namespace shockbench::verification {

INSTANTIATE_TEST_SUITE_P(SlowGates, AccuracyGate, ::testing::ValuesIn(gates_labelled(true)),
                         gate_name);

}  // namespace shockbench::verification
