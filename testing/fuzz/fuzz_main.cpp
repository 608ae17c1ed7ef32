// One libFuzzer executable per reader: SHOCKBENCH_FUZZ_TARGET names its harness
// (targets/fuzz_targets.hpp).

#include <cstddef>
#include <cstdint>

#include "targets/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shockbench::fuzz::SHOCKBENCH_FUZZ_TARGET(data, size);
  return 0;
}
