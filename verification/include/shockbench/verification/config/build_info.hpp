#pragma once
// Provenance of results: the code's commit and build flags, and the machine a run used.

#include <string>

namespace shockbench::verification {

std::string git_commit();   // at build time; "-dirty" if tracked files had changes
std::string build_flags();  // compiler, version and the flags of the hot loops
std::string code_version();
// "<CPU model>, <n> cores" from /proc/cpuinfo (or "unknown").
std::string machine_description();

}  // namespace shockbench::verification
