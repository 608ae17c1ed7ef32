#pragma once
// Reflecting (slip) walls on box faces by mirror ghost particles (docs/method.md sec. 5).
//
// For each real particle closer than `reach` to a wall face (distance d < reach, with
// reach >= support * h_max so every kernel sum that could see across the wall is complete), one
// ghost sits at its mirror image across that face. A particle within reach of two walls (an edge)
// also gets the double mirror image, and within reach of three (a corner) all seven images. A
// ghost copies every field of its parent (m, rho, p, u, h, cs, alpha, Omega, ...), with the
// components of v and a normal to each mirroring face reversed. On a cubic lattice whose faces
// lie halfway between rows (lattice.hpp) the ghosts continue the lattice exactly, so summation
// densities at the wall equal the interior ones. Close-packed lattices are not mirror-symmetric
// about a plane between rows, so their wall densities carry a small error, larger for a wall
// normal to axis 0 than for one between hexagonal rows (box_walls_test bounds both).
//
// Layout: ghosts are stored after the n_real real particles, in the same ParticleSet, ordered by
// parent index and then by reflection pattern (deterministic). Ghost ids are negative and unique:
// wall_ghost_id(parent id, pattern).
//
// Use, once per force evaluation:
//   ghosts.make(particles, n_real, spec, reach);   // after the drift and the boundary crossings
//   ... density loop over real particles (neighbours among reals and ghosts) ...
//   ghosts.update(particles, n_real);               // ghosts take their parents' new rho, p, ...
//   ... force loop ...
// update() also re-mirrors positions, so it is correct after parents move (e.g. a predictor
// step), as long as no particle comes within reach that had no ghost (call make() again then).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

// Reflection pattern of a ghost: bit 2k set if mirrored across the lower face of axis k,
// bit 2k + 1 if across the upper face (never both).
using ReflectionPattern = std::uint8_t;
constexpr ReflectionPattern reflect_bit(int axis, int side) {
  return static_cast<ReflectionPattern>(1u << (2 * axis + side));
}

// Negative and unique for each (parent id >= 0, pattern < 64) pair.
constexpr std::int64_t wall_ghost_id(std::int64_t parent_id, ReflectionPattern pattern) {
  return -1 - (parent_id * 64 + pattern);
}

template <int Dim>
class WallGhosts {
 public:
  // Erases particles [n_real, size()) and appends the mirror ghosts of the wall faces of `spec`
  // (validated) for the real particles [0, n_real). Returns the number of ghosts.
  // Throws std::invalid_argument if reach is not finite and > 0, if an axis with walls at both
  // faces is shorter than 2 * reach (double reflections across opposite walls are not made), or
  // if a real particle lies outside a wall face (call reflect_at_walls first; the message names
  // it).
  std::size_t make(ParticleSet<Dim>& particles, std::size_t n_real, const BoxFaces<Dim>& spec,
                   double reach);

  // Refreshes every field of every ghost from its parent: positions mirrored, normal components
  // of v and a reversed, everything else copied. O(ghosts), no allocation.
  // Throws std::logic_error if particles.size() != n_real + size().
  void update(ParticleSet<Dim>& particles, std::size_t n_real) const;

  std::size_t size() const { return parent_.size(); }
  // Index of each ghost's parent (ghost g is particle n_real + g).
  std::span<const std::size_t> parents() const { return parent_; }
  std::span<const ReflectionPattern> patterns() const { return pattern_; }

 private:
  std::vector<std::size_t> parent_;
  std::vector<ReflectionPattern> pattern_;
  Vec<Dim> lo_ = Vec<Dim>::Zero();
  Vec<Dim> hi_ = Vec<Dim>::Zero();
};

}  // namespace shockbench::solver
