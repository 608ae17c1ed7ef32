#pragma once
// The exact solution sampled at the particles, stored next to them in a snapshot.
//
// Layout, appended to an existing snapshot (replacing an earlier /Reference):
//   /Reference/<column name>        N doubles, particle i of /PartType0 at row i
//   /Reference/Jumps/Position       J doubles
//   /Reference/Jumps/Kind           J fixed-length strings ("shock", "contact", ...)
//   /Reference/Jumps/LeftStates     J x S doubles, state on the low-x side of each jump
//   /Reference/Jumps/RightStates    J x S doubles, state on the high-x side
//   /Reference/Jumps attribute StateNames: the S component names of a state
// Generic on purpose: solver/ does not know the exact solvers; the caller converts its
// solution to named columns and jump records.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace shockbench::solver {

// One sampled quantity, e.g. {"rho", ...}; one value per written particle.
struct ReferenceColumn {
  std::string name;
  std::vector<double> values;
};

// A discontinuity of the exact solution at the snapshot time.
struct JumpRecord {
  double position = 0.0;      // location along the shock normal (code units)
  std::string kind;           // e.g. "shock", "contact", "rarefaction head"
  std::vector<double> left;   // state on the low side, one value per JumpTable::state_names
  std::vector<double> right;  // state on the high side
};

struct JumpTable {
  std::vector<std::string> state_names;  // e.g. {"rho", "u", "p", "v"}
  std::vector<JumpRecord> jumps;
};

struct ReferenceData {
  std::vector<ReferenceColumn> columns;
  JumpTable jumps;
};

// Adds /Reference to the snapshot at `path` (atomically: a copy is modified, then renamed).
// Throws std::invalid_argument if a column name is empty, duplicated, contains '/' or is
// "Jumps", if a column does not hold one value per particle of the snapshot, or if a jump's
// state does not have state_names.size() values; std::runtime_error (naming the file) if the
// snapshot cannot be opened or written.
void write_reference(const std::filesystem::path& path, std::span<const ReferenceColumn> columns,
                     const JumpTable& jumps);

// Reads /Reference back (columns in the order written). Throws std::runtime_error naming the file
// and the dataset if it is missing or malformed.
ReferenceData read_reference(const std::filesystem::path& path);

}  // namespace shockbench::solver
