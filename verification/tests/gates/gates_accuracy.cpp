// The gates of verification/gates.yaml that CI runs (label accuracy), one ctest test each.

#include "support/gate_test.hpp"

namespace shockbench::verification {

INSTANTIATE_TEST_SUITE_P(Gates, AccuracyGate, ::testing::ValuesIn(gates_labelled(false)),
                         gate_name);

}  // namespace shockbench::verification
