#pragma once
// XDMF side files (.xmf) that let ParaView and VisIt open snapshots (snapshot.hpp).
//
// An .xmf file is XML describing where the heavy data lives: here a Polyvertex grid of N
// particles whose XYZ geometry is /PartType0/Coordinates (N x 3, zero-padded in 1D and 2D) and
// whose node attributes are Density, Pressure, InternalEnergy, SmoothingLength, Velocity
// (vector) and ParticleIDs, each pointing into the .h5 file by a path relative to the .xmf
// (so the output directory can be moved). Files are written atomically (temporary + rename).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace shockbench::solver {

// One snapshot of a series.
struct XdmfEntry {
  std::string h5_file;  // snapshot file name relative to the .xmf file's directory
  std::size_t n = 0;    // number of particles written in it
  double time = 0.0;    // its simulation time (code units)
};

// Writes a single-snapshot .xmf. Version 3.0, using only elements that XDMF 2 also defines
// (Grid, Time, Topology, Geometry, Attribute, DataItem), so either ParaView reader opens it.
// Throws std::invalid_argument if h5_file is empty, absolute, or contains ':' (XDMF's
// file:path separator), or if dim is not 1, 2 or 3; std::runtime_error if the file cannot be
// written.
void write_xdmf_snapshot(const std::filesystem::path& xmf_path, const std::string& h5_file,
                         std::size_t n, int dim, double time);

// Writes a temporal collection of the given snapshots, in the given order, so that ParaView
// opens the whole run as one time series. Same exceptions as write_xdmf_snapshot.
void write_xdmf_series(const std::filesystem::path& xmf_path, std::span<const XdmfEntry> entries,
                       int dim);

}  // namespace shockbench::solver
