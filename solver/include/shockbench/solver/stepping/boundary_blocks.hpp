#pragma once
// The boundary blocks a Simulation appends behind its real particles (the order of inflow.hpp,
// except that the outflow layers come after the polygon images and get none themselves):
//   reals | inflow buffer | polygon images (parents: reals, buffer) | outflow layers | box images
// and the open-boundary exchange between steps, when particles join from the inflow buffer and
// leave through the outflows. Owns the BoundarySpec the blocks are made from.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <shockbench/solver/boundaries/boundary_flux.hpp>
#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/boundaries/polygon_walls.hpp>
#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

// What one exchange moved: the particles that joined and those removed (both empty if nothing
// crossed), and the inflow rows joined so far (empty without an inflow).
template <int Dim>
struct OpenExchange {
  bool happened = false;
  BoundaryFlux<Dim> joined, removed;
  std::optional<std::int64_t> inflow_rows_joined;
  std::int64_t inflow_rows_made = 0;
};

template <int Dim>
class BoundaryBlocks {
 public:
  // Takes the spec (validated by the caller) and makes its inflow buffer, outflows and body
  // outlines; the buffer resumes from rows_joined and rows_made (0: as the clock asks) at
  // `time`. n_real: the real particles.
  void open(BoundarySpec<Dim> spec, double time, std::int64_t rows_joined, std::int64_t rows_made,
            std::size_t n_real);
  // The inflow buffer's rows made so far (0 without an inflow), which a restart carries.
  std::int64_t inflow_rows_made() const { return buffer_ ? buffer_->rows_made() : 0; }

  const BoundarySpec<Dim>& spec() const { return spec_; }
  const BoxFaces<Dim>& box_faces() const { return spec_.box_faces; }
  const Box<Dim>& box() const { return spec_.box_faces.box; }

  // Appends the blocks (particles must hold the reals only) for parents within `reach` of a
  // boundary, at the evaluation time `time`. Returns the number of images made.
  std::size_t make(ParticleSet<Dim>& particles, std::size_t n_real, double time, double reach);
  // Refreshes the blocks of the last make() from their parents (the buffer from its clock).
  void update(ParticleSet<Dim>& particles, double time);
  // True if particles holds exactly the reals and the blocks of the last make().
  bool in_place(const ParticleSet<Dim>& particles, std::size_t n_real) const {
    return box_offset_ >= n_real && particles.size() == box_offset_ + ghosts_.size();
  }
  // True if some block exists or can exist (the parents of images must not move too far).
  bool has_images(const ParticleSet<Dim>& particles) const {
    return box_offset_ < particles.size() || spec_.extended();
  }
  // Index of the first box-face image: everything before it is a parent of some image.
  std::size_t box_offset() const { return box_offset_; }
  // Forgets the box images (after the reals were replaced wholesale, as by a remap).
  void forget_box_images() { ghosts_ = WallGhosts<Dim>{}; }

  // Joins the inflow buffer's ready row and removes the reals beyond an exit plane, at `time`,
  // when a row is ready or a real particle is beyond an exit, and then only if a rebuild is
  // expected anyway or the particle is a kernel radius (support h) beyond. Erases the blocks
  // and updates n_real. Throws std::runtime_error if every particle left.
  OpenExchange<Dim> exchange(ParticleSet<Dim>& particles, std::size_t& n_real, double time,
                             bool rebuild_expected, double support);

  // Reflects the reals that crossed a wall face or entered a body; returns their count.
  std::size_t reflect(ParticleSet<Dim>& particles, std::size_t n_real) const;

  std::size_t particles_joined() const { return joined_; }
  std::size_t particles_removed() const { return removed_; }
  void restore_counts(std::size_t joined, std::size_t removed) {  // a restart's counts
    joined_ = joined;
    removed_ = removed;
  }
  // The outflows' departed particles (outflow.hpp), one set per outflow in the spec's order.
  std::vector<ParticleSet<Dim>> departed() const;
  // Throws std::invalid_argument if the count of sets differs from the outflows'.
  void restore_departed(std::vector<ParticleSet<Dim>> departed);

 private:
  BoundarySpec<Dim> spec_;
  WallGhosts<Dim> ghosts_;
  std::optional<InflowBuffer<Dim>> buffer_;
  std::vector<OutflowBoundary<Dim>> outflows_;
  PolygonWallGhosts polygon_ghosts_;   // 2D only
  std::vector<BodyOutline> outlines_;  // of spec_.bodies, for the reflections after each drift
  std::size_t box_offset_ = 0;         // index of the first box-face image (n_real if no blocks)
  std::size_t joined_ = 0, removed_ = 0;
};

}  // namespace shockbench::solver
