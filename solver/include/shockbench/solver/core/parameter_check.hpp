#pragma once
// One way to reject a bad parameter: std::invalid_argument naming it, the allowed range and the
// value given, e.g. "SodParams.resolution must be > 0 (got -3)".

#include <string_view>

namespace shockbench::solver {

// Throws std::invalid_argument("<name> must be <rule> (got <value>)") unless ok.
void require_parameter(bool ok, std::string_view name, std::string_view rule, double value);

}  // namespace shockbench::solver
