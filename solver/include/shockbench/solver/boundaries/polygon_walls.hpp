#pragma once
// Slip walls along the outlines of solid bodies in 2D (body.hpp), by mirror ghost particles
// (docs/method.md sec. 5): the generalisation of box_walls.hpp to inclined walls and corners.
//
// Rule. For each parent particle p (outside every body) and each segment s of a body with
// distance(p, s) < reach, the candidate ghost is the mirror image of p across the line of s,
// velocity and acceleration reflected (v - 2 (v.n) n), every scalar copied. It is kept only if
//   (1) it lies inside the body (so no ghost ever lands in the fluid), and
//   (2) s is the segment of the body nearest to it (ties within 1e-9 reach go to the lowest
//       segment index): each point behind the wall is the image across one segment only.
// In addition, at each concave corner (fluid angle < 180 deg) a particle within reach of both
// segments that faces both (the feet of its perpendiculars fall on both segments) gets the
// double mirror images R_b R_a p and R_a R_b p (one if they coincide), each kept if it lies
// inside the body.
//
// What this gives for a uniform state on a cubic lattice (polygon_walls_density_test, 40
// particles per unit length, h = 1.2 Delta; errors of the summation density relative to the
// interior, and of the normal pressure acceleration in units of P / (rho h)):
//   flat wall halfway between rows, and an inclined wall with rows parallel to it: the images
//                            continue the lattice; exact (round-off).
//   concave 90 deg corner    single images fill the two half-planes, the double image the
//                            quadrant behind both walls: exact (the foot of the step).
//   convex 270 deg corner    images across the face and across the top both cover the body's
//                            quadrant; rule (2) splits it along the bisector: exact (step top).
//   concave obtuse corner    (wedge ramp start, 180 - theta): the double images of particles
//                            facing both walls land in the fluid and are dropped; images across
//                            each segment's line of particles beyond the segment's end fill the
//                            region below the corner, rule (2) splitting it along the bisector.
//   walls cutting the lattice (inclined, or off the rows): particles sit at every distance from
//                            the wall, and one very close to it meets its own image, so density
//                            and normal acceleration are off near the wall (still far less than
//                            with no ghosts; polygon_walls_density_test bounds them). That is
//                            the cut lattice's error, which aligned rows remove.
// Each corner kind above tiles the body near the corner exactly once in the continuum sense
// (polygon_walls_test: each body point near a corner is the image of exactly one fluid point).
// Acute concave corners (fluid angle < 90 deg) would need the images of the whole reflection
// group; they get the two double images only, so their coverage is approximate (not tested).
//
// Layout and call points (see inflow.hpp for the whole layout): the ghosts are appended at the
// end of the set; their parents are [0, n_parents), normally every particle before them (reals,
// inflow buffer, outflow layer), so the buffer and the outflow layer get wall images too.
//   reflect_out_of_bodies(particles, n_real, bodies);        // after the drift
//   ... inflow refill, outflow ghosts ...
//   walls.make(particles, particles.size(), bodies, reach);  // at a rebuild
//   ... box-wall ghosts last (WallGhosts requires its block at the end) ...
//   ... density loop ...; outflow.update(p); walls.update(p); box_ghosts.update(...)
// Bodies are only read during make(); update() uses the mirror maps it stored.
// Ghost ids: polygon_ghost_id(parent id, k) for the k-th ghost of that parent: negative, unique
// per (parent id, k < 16), and never equal to a box-wall or outflow ghost id.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <shockbench/solver/boundaries/body.hpp>
#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

// Patterns 3 + 4k (both faces of axis 0 set) are never box-wall reflection patterns. A parent
// that is itself a ghost (negative id, e.g. of the outflow layer) maps to the bottom of the
// int64 range instead, which box-wall ids only reach for parent ids above 2^57.
constexpr std::int64_t polygon_ghost_id(std::int64_t parent_id, std::size_t k) {
  if (parent_id < 0) {
    return std::numeric_limits<std::int64_t>::min() + (-(parent_id + 1)) * 16
           + static_cast<std::int64_t>(k % 16);
  }
  return wall_ghost_id(parent_id, static_cast<ReflectionPattern>(3 + 4 * (k % 16)));
}

// A mirror map x -> L x + offset: one reflection, or the product of two at a corner. L is kept
// as plain doubles, not an Eigen 2x2 matrix: the library and its users may be built with
// different SIMD flags, which change the alignment (and so the layout) of a Matrix2d member.
struct WallMirror {
  std::array<double, 4> linear{1.0, 0.0, 0.0, 1.0};  // L row-major: L00, L01, L10, L11
  Vec<2> offset = Vec<2>::Zero();
  std::size_t body = 0;
  std::size_t segment = 0;            // mirrored across this segment's line (first, if double)
  std::size_t second_segment = npos;  // then across this one; npos for a single mirror
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  bool is_double() const { return second_segment != npos; }
  Vec<2> map_vector(const Vec<2>& v) const {
    return Vec<2>(linear[0] * v[0] + linear[1] * v[1], linear[2] * v[0] + linear[3] * v[1]);
  }
  Vec<2> apply(const Vec<2>& x) const { return map_vector(x) + offset; }
};

class PolygonWallGhosts {
 public:
  // Appends the ghosts of parents [0, n_parents) for every body (each validated) at the end of
  // the set. Returns the number of ghosts. Throws std::invalid_argument if reach is not finite
  // and > 0, if n_parents > particles.size(), or if a parent within reach of a body lies inside
  // it (call reflect_out_of_bodies first; the message names the particle and the body).
  std::size_t make(ParticleSet<2>& particles, std::size_t n_parents, std::span<const Body> bodies,
                   double reach);

  // Refreshes every ghost from its parent through its mirror map (positions, v and a mapped,
  // scalars copied). No allocation. Throws std::logic_error if the block is gone.
  void update(ParticleSet<2>& particles) const;

  std::size_t size() const { return parent_.size(); }
  std::size_t offset() const { return offset_; }  // index of the first ghost
  std::span<const std::size_t> parents() const { return parent_; }
  std::span<const std::uint32_t> mirror_of() const { return mirror_of_; }  // per ghost
  std::span<const WallMirror> mirrors() const { return mirrors_; }

 private:
  std::vector<std::size_t> parent_;
  std::vector<std::uint32_t> mirror_of_;
  std::vector<std::uint8_t> ordinal_;
  std::vector<WallMirror> mirrors_;
  std::vector<std::uint8_t> near_;  // scratch of make(): segment within reach of the parent
  std::size_t offset_ = 0;
};

// Reflects every real particle [0, n_real) found inside a body back out: position mirrored
// across the line of the nearest segment and velocity reflected (specular), repeated (at most
// four times, e.g. twice behind a concave corner) until it is outside. Returns the number of
// reflections (a diagnostic: with ghosts the pressure should stop particles before a wall).
// Throws std::runtime_error naming the particle if it is still inside after four.
std::size_t reflect_out_of_bodies(ParticleSet<2>& particles, std::size_t n_real,
                                  std::span<const BodyOutline> outlines);
// The same with the outlines built for this call (a run keeps its own: see BodyOutline).
std::size_t reflect_out_of_bodies(ParticleSet<2>& particles, std::size_t n_real,
                                  std::span<const Body> bodies);

}  // namespace shockbench::solver
