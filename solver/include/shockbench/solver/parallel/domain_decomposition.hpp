#pragma once
// A run's particles split over MPI ranks (docs/architecture.md, "MPI"): each rank owns a
// contiguous range of a Morton (Z-order) key over the box, cut at equal particle counts from one
// global histogram of the keys, and holds a halo: a copy of every other rank's particle that can
// be a neighbour of one of its own, periodic images by minimum image like the serial run's. The
// histogram's bins are the cells of a coarse grid (2^12 cells: 16^3, 64^2 or 4096); the halo is
// chosen against the cells the other ranks hold particles in, with their largest h there. A
// rank whose domain touches a wall makes the wall images of its halo itself (they are its
// halo's images, made with its own).
//
// Layout of a rank's ParticleSet: owned particles [0, n_owned), then the halo, then whatever
// boundary blocks the Simulation appends. Nothing here writes an owned particle's fields except
// migrate(), which moves whole particles.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/parallel/communicator.hpp>

namespace shockbench::solver {

// Per-particle columns outside the ParticleSet that must move with their particles (an
// integrator's start-of-step values): each of size n_owned, or empty when not in use.
template <int Dim>
struct CarriedColumns {
  std::vector<std::vector<Vec<Dim>>*> vectors;
  std::vector<std::vector<double>*> scalars;
};

// Which fields a refresh sends: all of them, what the step changed before the density pass
// (position, velocity, u, h, alpha, level), or what the density pass and the switches made
// for the force pass (rho, p, c, h, Omega, alpha, div v, |curl v|).
enum class HaloFields { all, moved, evaluated };

struct DecompositionStats {
  std::size_t owned = 0, halo = 0;  // this rank's, at the last rebuild
  std::size_t migrations = 0, rebalances = 0;
  double imbalance = 0.0;  // max owned / mean owned - 1 at the last rebuild
};

// A rank's part of a set in id order: rows [first, first + particles.size()) of `total`.
template <int Dim>
struct IdBlock {
  ParticleSet<Dim> particles;
  std::uint64_t first = 0;
  std::uint64_t total = 0;
};

template <int Dim>
class DomainDecomposition {
 public:
  // threshold: the imbalance (max / mean - 1) above which the cuts are made again.
  DomainDecomposition(const Communicator& comm, const Box<Dim>& box, double threshold = 0.05);

  // The owner of a position under the current cuts.
  int owner(const Vec<Dim>& x) const;
  // From a set every rank holds in full (a start or a restart): cuts at equal counts, then
  // keeps this rank's share, in the set's order.
  void keep_own_share(ParticleSet<Dim>& particles);
  // At a rebuild: re-cuts when the imbalance passes the threshold, then sends every owned
  // particle [0, n_owned) (and its carried columns) to its owner. Drops anything after n_owned.
  void migrate(ParticleSet<Dim>& particles, std::size_t& n_owned, CarriedColumns<Dim> carried);
  // Appends the halo after the owned particles: every other rank's particle j within
  // reach_factor * max(h_j, this rank's largest h in the cell) of a coarse cell this rank holds
  // particles in (minimum image in periodic directions), all fields. Collective.
  void make_halo(ParticleSet<Dim>& particles, std::size_t n_owned, double reach_factor);
  // Refreshes those fields of the halo from the owners (the particles make_halo chose).
  void refresh_halo(ParticleSet<Dim>& particles, std::size_t n_owned, HaloFields fields);
  std::size_t halo_size() const { return halo_; }

  // Every rank's owned particles gathered on rank 0 in id order (empty elsewhere). Collective.
  ParticleSet<Dim> gather(const ParticleSet<Dim>& particles, std::size_t n_owned) const;
  // This rank's share of the id order, for a snapshot every rank writes together: the owned
  // particles redistributed so that rank r holds the r-th of K equal ranges of id values,
  // sorted by id. Collective.
  IdBlock<Dim> id_block(const ParticleSet<Dim>& particles, std::size_t n_owned) const;

  const Communicator& comm() const { return comm_; }
  const DecompositionStats& stats() const { return stats_; }

 private:
  std::uint64_t key(const Vec<Dim>& x) const;
  void cut(const ParticleSet<Dim>& particles, std::size_t n, bool local_counts_only);

  const Communicator& comm_;
  Box<Dim> box_;
  double threshold_;
  std::vector<std::uint64_t> cuts_;  // rank r owns keys in [cuts_[r], cuts_[r + 1])
  std::vector<std::size_t> send_;    // halo: owned indices, grouped by the rank they go to
  std::vector<int> send_particles_;  // how many of send_ go to each rank
  std::size_t halo_ = 0;
  DecompositionStats stats_;
  // Buffers kept from step to step: a refresh allocates nothing once they have grown.
  std::vector<double> send_buffer_, recv_buffer_;
  std::vector<int> send_counts_, recv_counts_;
};

// Particles as doubles for the wire (every ParticleSet field; id and level exactly).
template <int Dim>
constexpr std::size_t packed_width() {
  return 3 * Dim + 15;
}
template <int Dim>
void pack_particle(const ParticleSet<Dim>& p, std::size_t i, std::vector<double>& out);
template <int Dim>
void unpack_particle(std::span<const double> in, ParticleSet<Dim>& p, std::size_t i);

}  // namespace shockbench::solver
