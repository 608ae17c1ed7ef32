#pragma once
// The snapshot layouts `judge` reads, one reader each (docs/output-files.md, "judge"):
//   swift       SWIFT snapshots and initial conditions: /Header, /HydroScheme, /Units,
//               /PartType0 (Coordinates N x 3, Velocities, Masses, Densities, Pressures,
//               InternalEnergies, SmoothingLengths; the initial conditions' singular names)
//   phantom     Phantom HDF5 as phantom2hdf5 writes it: /header scalar datasets, /particles
//               (xyz, vxyz, h, u, itype); 3D, density from h
//   shockbench  ShockBench's own snapshots (SWIFT's layout with /Header Code "ShockBench"),
//               read bit for bit by the solver's snapshot reader
//   columns     text with a header line naming columns of x, y, z, vx, vy, vz, m, rho, p, u, h,
//               separated by commas or whitespace
// Each reader throws ParameterError with one line naming the file and what is wrong with it.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <shockbench/verification/snapshots/particle_table.hpp>

namespace shockbench::verification {

std::string_view to_string(SnapshotFormat format);
// "swift", "phantom", "shockbench", "columns"; "auto" gives nothing (detect). Throws
// ParameterError naming --format and the allowed values otherwise.
std::optional<SnapshotFormat> parse_snapshot_format(std::string_view text);

// The layout of a file, from its content: HDF5 with /Header Code "ShockBench", with /PartType0
// (SWIFT), with /header and /particles (Phantom); text with a header line (columns). Throws
// ParameterError for a missing file or an unknown layout, naming what the file holds.
SnapshotFormat detect_snapshot_format(const std::filesystem::path& file);

// Reads a file in the given layout, or the detected one; `dim` (0: the file's) is the dimension
// the caller asks for where a layout does not store one.
ParticleTable read_particle_table(const std::filesystem::path& file,
                                  std::optional<SnapshotFormat> format, int dim = 0);

// Columns already in memory (another program's arrays), named and checked as the columns format
// names and checks them: the dimension from x, y, z, each coordinate with its velocity, one value
// per particle in every column. `name` stands for the file in the table and in messages.
ParticleTable table_from_columns(const std::string& name,
                                 const std::map<std::string, std::vector<double>>& columns);

}  // namespace shockbench::verification
