#pragma once
// HDF5 snapshots in SWIFT's layout, which are also restart files.
//
// Layout (h5py, swiftsimio and yt read it; yt's SWIFT frontend only auto-detects files whose
// /Header Code is "SWIFT", so open ours with yt.frontends.swift.SwiftDataset(path)):
//   /Header       NumPart_Total, NumPart_ThisFile (6 x uint64, only type 0 nonzero),
//                 NumPart_Total_HighWord (6 x uint32 zero), MassTable (6 x 0.0), Time,
//                 Redshift = 0, Scale-factor = 1, BoxSize (3 values: hi - lo, padded with 1 in
//                 the unused directions of 1D and 2D as SWIFT's low-dimensional examples do),
//                 Dimension, Code, NumFilesPerSnapshot = 1, ThisFile = 0; ShockBench extensions
//                 BoxLo, BoxHi, Periodic (Dim values each; SWIFT assumes lo = 0, we do not shift
//                 positions so that a restart is bit for bit).
//   /Units, /InternalCodeUnits  "Unit mass/length/time/current/temperature in cgs (U_*)" = 1:
//                 ShockBench works in code units (dimensionless); 1 tells tools "no conversion".
//   /Cosmology, /Policy, /RuntimePars, /SubgridScheme  the few entries yt and swiftsimio expect
//                 (non-cosmological run, PeriodicBoundariesOn).
//   /Parameters   every resolved parameter of the run, one typed attribute each.
//   /HydroScheme  Scheme, Paper, Kernel function, Kernel eta, CFL parameter, then the
//                 viscosity and switch parameters.
//   /Code         Code, Code Version, Git Revision, Build flags, HDF5 library version.
//   /RunState     Step, Time, TimeStep, NextOutputIndex and the caller's integrator state.
//   /PartType0    one dataset per ParticleSet field (see snapshot_fields in the sources):
//                 Coordinates, Velocities, Accelerations (N x 3 double, zero-padded in 1D/2D),
//                 Masses, Densities, InternalEnergies, InternalEnergyRates, Pressures,
//                 SoundSpeeds, SmoothingLengths, Omega, ViscosityParameters, ViscosityRates,
//                 VelocityDivergences, VelocityCurls, VelocityDivergenceRates (N double),
//                 ParticleIDs (N int64), Levels (N uint8). Doubles are stored as IEEE
//                 binary64, uncompressed: reading returns the same bits.
//   free-form groups of SnapshotMetadata::extra_groups, and /Reference (snapshot_reference.hpp).
//
// Writes are atomic (atomic_write.hpp): the file is written to a temporary sibling and renamed
// over `path`, so a crash leaves either the old file or the new one. Not thread-safe. A
// decomposed run's ranks write one file together (write_snapshot_together), particles in id
// order.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/solver/parallel/domain_decomposition.hpp>

namespace shockbench::solver {

// A metadata value, stored as an HDF5 attribute of the matching type (string: fixed-length
// ASCII as SWIFT writes it; double: IEEE binary64; int64: 64-bit signed integer).
using AttributeValue = std::variant<std::string, double, std::int64_t>;

// Ordered key -> value list; the order is kept in the file (HDF5 creation order) and on reading.
// Keys must be non-empty and unique within a list.
using AttributeList = std::vector<std::pair<std::string, AttributeValue>>;

// A free-form root group: attributes, and one-dimensional double datasets (state a restart
// needs that is too large for attributes). The name must not contain '/' nor be one of the
// groups listed above; array names must be non-empty, unique and contain no '/'.
struct AttributeGroup {
  std::string name;
  AttributeList attributes;
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
};

// Everything a snapshot stores besides the particles. The dimension is the template parameter
// (written as /Header Dimension and checked on reading). Reserved keys, which the writer sets
// itself: "Scheme", "Paper", "Kernel function", "Kernel eta", "CFL parameter" in
// scheme_parameters; "Step", "Time", "TimeStep", "NextOutputIndex" in run_state.
template <int Dim>
struct SnapshotMetadata {
  // Simulation state (code units).
  double time = 0.0;                   // simulation time of the snapshot
  std::int64_t step = 0;               // number of completed steps
  double dt = 0.0;                     // time step the integrator would take next
  std::int64_t next_output_index = 0;  // index of the next snapshot to write
  AttributeList run_state;             // anything else the integrator needs to resume
  Box<Dim> box;                        // domain and its periodic directions

  // Provenance.
  std::string code_name = "ShockBench";
  std::string code_version;
  std::string git_commit;
  std::string build_flags;

  // Hydro scheme: its name, the paper it implements, the kernel and the parameters.
  std::string scheme_name;
  std::string scheme_reference;  // e.g. "Price (2012), J. Comput. Phys. 231, 759"
  std::string kernel;
  double eta = 0.0;                 // h = eta (m / rho)^(1/Dim)
  double cfl = 0.0;                 // Courant factor
  AttributeList scheme_parameters;  // viscosity and switch parameters, in order

  AttributeList parameters;                  // every resolved parameter of the run
  std::vector<AttributeGroup> extra_groups;  // free-form groups
};

template <int Dim>
struct Snapshot {
  ParticleSet<Dim> particles;
  SnapshotMetadata<Dim> metadata;
  // The outflows' departed particles of a restart file (Simulation::departed(), outflow.hpp),
  // one set per outflow, in groups /OutflowDeparted0, 1, ... with PartType0's datasets. Empty
  // when the file has none.
  std::vector<ParticleSet<Dim>> departed;
};

// Writes particles [0, n_write) (the real particles; ghosts stored after them are excluded) and
// the metadata to `path`, atomically.
// Throws std::invalid_argument if n_write > particles.size() or a metadata key is empty,
// duplicated or reserved (message names it); std::runtime_error (naming the file) if HDF5 or
// the file system fails, in which case `path` is left as it was.
// `departed`: the outflows' departed sets of a restart file (Snapshot::departed), if any.
template <int Dim>
void write_snapshot(const std::filesystem::path& path, const ParticleSet<Dim>& particles,
                    std::size_t n_write, const SnapshotMetadata<Dim>& metadata,
                    std::span<const ParticleSet<Dim>> departed = {});

// A decomposed run's snapshot, written by the ranks of `comm` together (collective): each passes
// its block of the id order (Simulation::id_block) and the same metadata, and the file is the
// one write_snapshot makes of the whole set in id order. Parallel HDF5 with collective
// transfers; atomic as write_snapshot (the root renames the file once every rank has closed it).
// Throws as write_snapshot does, on every rank; std::logic_error if the ranks' metadata differ,
// or for more than one rank in a build without parallel HDF5 (collective_snapshots()).
template <int Dim>
void write_snapshot_together(const std::filesystem::path& path, const IdBlock<Dim>& block,
                             const SnapshotMetadata<Dim>& metadata, const Communicator& comm);
// Whether this build writes one snapshot from several ranks (MPI and parallel HDF5).
bool collective_snapshots();

// Reads a snapshot written by write_snapshot back, every field bit for bit, and its metadata
// (lists in the order written; groups other than the standard ones become extra_groups).
// Throws std::runtime_error with a one-line message naming the file and the group, dataset or
// attribute when the file is missing, is not HDF5, holds another dimension, or lacks a dataset
// or has one of the wrong size or type. Never prints to stderr.
template <int Dim>
Snapshot<Dim> read_snapshot(const std::filesystem::path& path);

extern template void write_snapshot<1>(const std::filesystem::path&, const ParticleSet<1>&,
                                       std::size_t, const SnapshotMetadata<1>&,
                                       std::span<const ParticleSet<1>>);
extern template void write_snapshot<2>(const std::filesystem::path&, const ParticleSet<2>&,
                                       std::size_t, const SnapshotMetadata<2>&,
                                       std::span<const ParticleSet<2>>);
extern template void write_snapshot<3>(const std::filesystem::path&, const ParticleSet<3>&,
                                       std::size_t, const SnapshotMetadata<3>&,
                                       std::span<const ParticleSet<3>>);
extern template void write_snapshot_together<1>(const std::filesystem::path&, const IdBlock<1>&,
                                                const SnapshotMetadata<1>&, const Communicator&);
extern template void write_snapshot_together<2>(const std::filesystem::path&, const IdBlock<2>&,
                                                const SnapshotMetadata<2>&, const Communicator&);
extern template void write_snapshot_together<3>(const std::filesystem::path&, const IdBlock<3>&,
                                                const SnapshotMetadata<3>&, const Communicator&);
extern template Snapshot<1> read_snapshot<1>(const std::filesystem::path&);
extern template Snapshot<2> read_snapshot<2>(const std::filesystem::path&);
extern template Snapshot<3> read_snapshot<3>(const std::filesystem::path&);

}  // namespace shockbench::solver
