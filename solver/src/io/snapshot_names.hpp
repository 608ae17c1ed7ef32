#pragma once
// Attribute names that the snapshot writer sets and the reader reads back into
// SnapshotMetadata fields. SWIFT's names where SWIFT has one ("Kernel eta", "Git Revision").

#include <array>

namespace shockbench::solver::snapshot_names {

// /Header
inline constexpr const char* dimension = "Dimension";
inline constexpr const char* box_lo = "BoxLo";
inline constexpr const char* box_hi = "BoxHi";
inline constexpr const char* periodic = "Periodic";

// /HydroScheme
inline constexpr const char* scheme = "Scheme";
inline constexpr const char* paper = "Paper";
inline constexpr const char* kernel = "Kernel function";
inline constexpr const char* eta = "Kernel eta";
inline constexpr const char* cfl = "CFL parameter";
inline constexpr std::array<const char*, 5> hydro_scheme_keys = {scheme, paper, kernel, eta, cfl};

// /Code
inline constexpr const char* code = "Code";
inline constexpr const char* code_version = "Code Version";
inline constexpr const char* git_revision = "Git Revision";
inline constexpr const char* build_flags = "Build flags";

// /RunState
inline constexpr const char* step = "Step";
inline constexpr const char* time = "Time";
inline constexpr const char* time_step = "TimeStep";
inline constexpr const char* next_output = "NextOutputIndex";
inline constexpr std::array<const char*, 4> run_state_keys = {step, time, time_step, next_output};

}  // namespace shockbench::solver::snapshot_names
