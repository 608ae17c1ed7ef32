#pragma once
// The case, variant and gate files compiled into the program (generated from
// verification/cases/*.yaml, verification/variants.yaml and verification/gates.yaml).

#include <string_view>
#include <vector>

namespace shockbench::verification {

struct EmbeddedFile {
  std::string_view name;  // path relative to verification/, e.g. "cases/sod.yaml"
  std::string_view contents;
};

const std::vector<EmbeddedFile>& embedded_files();

}  // namespace shockbench::verification
