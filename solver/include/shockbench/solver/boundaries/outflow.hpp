#pragma once
// Outflow through one face of the box (docs/method.md sec. 5): particles leave through the face,
// are deleted a margin beyond it, and a zero-gradient ghost layer beyond the deletion plane
// (shifted copies, and with departures the departed particles themselves) completes the kernel sums
// of the particles still there.
//
// Geometry along the outflow axis (upper face, flow along +axis; mirrored for a lower face):
//   x_out                the outflow face (the end of the measured domain)
//   x_exit = x_out + margin   the deletion plane: real particles with x > x_exit are removed
//   ghosts               copies of the real particles in (x_exit - L, x_exit], shifted by +L
// With margin >= support * h_max no particle of the measured domain x <= x_out ever has a ghost
// in its kernel: the ghosts only keep the margin particles' densities and pressures sane.
//
// Why translated copies, not mirror images. A mirror ghost (x -> 2 x_exit - x) is the standard
// image for a wall, where particles stay at a distance from the plane. Here the flow crosses the
// plane: a particle at x_exit - e has its mirror at x_exit + e, so every row that approaches the
// plane meets its own image, and the density of that row rises by tens of percent at the phase
// where it reaches the plane. A copy shifted by L instead continues the particle distribution
// seamlessly whenever L is a multiple of the local row spacing (exactly, for a lattice:
// outflow_test), whatever the lattice phase. The copy carries its parent's velocity (not reversed)
// and every other field unchanged: a zero-gradient (free) condition for a supersonic exit, where
// nothing propagates back upstream. The price: a state that varies along the axis is repeated with
// period L beyond x_exit, a jump of L dq/dx at the plane, felt by margin particles only. Layer
// thickness: L = the smallest multiple of spec.row_spacing that is >= the reach given to
// make_ghosts (row_spacing 0: L = reach).
//
// Departures (spec.departure_mach >= 0). The shifted copies continue a distribution exactly
// only when L is a multiple of its row period along the axis. Behind a shock the rows are closer
// (or oblique), the copies' rows then sit at the fixed offset L mod period from the stream's own,
// and the particles at the plane see a permanent seam (outflow_test). Through a supersonic exit
// that only disturbs the margin; through one whose normal speed is subsonic it travels upstream
// and moves the shock (docs/design-notes.md, the flow cases). A departing particle, one that
// crosses the deletion plane at a normal speed of at least departure_mach times its sound speed,
// therefore stays as a ghost: it moves on along x(t) = x_d + v (t - t_d) with every other field
// frozen, until it is L beyond the plane (or enters a body or crosses a box wall: the driver's
// accept). The layer beyond the plane is then the stream itself, with no seam whatever its spacing
// (to round-off, outflow_test). Only the parents slower than that (flow along the face, a region at
// rest) get copies, and where the stream departs they get none. A subsonic departure can take the
// pressure of a given far field (spec.far_pressure): the one characteristic that enters through a
// subsonic exit carries it. The departed are state outside the particle set: a bit-for-bit restart
// passes them back (departed_state, restore_departed).
//
// Initial particles should fill the margin too, up to the deletion plane, with the margin a whole
// number of rows: a lattice that stops short of the plane leaves a gap between its last row and
// the ghost layer until its rows reach the plane.
//
// Call points, in the particle layout of inflow.hpp:
//   flux = outflow.remove(particles, n_real);   // at a rebuild, after the drift: compacts the
//   n_real -= flux.particles;                   //   reals in order, erases [n_real, end)
//   ... inflow refill (appends the buffer) ...
//   outflow.make_ghosts(particles, n_real, reach);   // appends the layer at the end
//   ... polygon walls, box walls (parents: everything before them) ...
//   ... density loop ...; outflow.update(particles); then the later ghost blocks' updates
// Ghost ids: outflow_ghost_id(parent id), negative and distinct from every box-wall ghost id.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <shockbench/solver/boundaries/boundary_flux.hpp>
#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

template <int Dim>
struct OutflowSpec {
  int axis = 0;              // the outflow face is normal to this axis
  int side = 1;              // 1: the upper face, flow leaves along +axis; 0: the lower face
  double face = 0.0;         // x_out, position of the face along the axis
  double margin = 0.0;       // x_exit - x_out >= 0 (length); support * h_max keeps ghosts out of
                             // the measured domain
  double row_spacing = 0.0;  // particle row spacing along the axis at the exit, >= 0 (0: none)
  // Tangential part of the copies' shift, per unit of L, along the other axes (the component
  // along `axis` is ignored): the copies move by L e_axis + L slope, each tangential component
  // rounded to a whole number of row_spacing when that is > 0 (so a lattice still continues).
  // A wall that crosses the exit at an angle needs it: with a shift normal to the face, the
  // copies of the fluid along an inclined wall land L / tan(angle) off the wall, leaving a
  // layer along it beyond the exit plane with neither copies nor mirrors (outflow_test). With
  // the slope of the wall the copies continue the fluid along it, and along the streamlines
  // beside it.
  Vec<Dim> slope = Vec<Dim>::Zero();
  // Departed particles: a real particle that crosses the deletion plane with a normal speed of
  // at least departure_mach times its sound speed stays as a ghost, moving on at its velocity
  // with its state frozen, until it is a layer L beyond the plane; only the slower parents get
  // translated copies. < 0: off (copies only).
  double departure_mach = -1.0;
  // Pressure of the far field beyond the exit, at a position (empty: none). A departed particle
  // whose normal speed is subsonic takes it (density and energy along its own isentrope): the
  // one characteristic that enters through a subsonic exit brings the far field's pressure.
  // Supersonic departures keep their state (nothing enters).
  std::function<double(const Vec<Dim>&)> far_pressure{};
};

// Negative, unique per parent id >= 0, and never equal to a wall_ghost_id (pattern 0 is never a
// box-wall reflection pattern).
constexpr std::int64_t outflow_ghost_id(std::int64_t parent_id) {
  return wall_ghost_id(parent_id, 0);
}

template <int Dim>
class OutflowBoundary {
 public:
  // Throws std::invalid_argument naming the field if the spec is out of range.
  explicit OutflowBoundary(const OutflowSpec<Dim>& spec);

  // Removes the real particles beyond the deletion plane, keeping the others in order (no
  // reallocation), and erases everything after the reals (buffers, ghosts: rebuilt anyway).
  // Returns the removed particles and their totals. Throws std::invalid_argument if
  // n_real > particles.size().
  BoundaryFlux<Dim> remove(ParticleSet<Dim>& particles, std::size_t n_real);

  // Appends, at the end of the set, a ghost for each real particle [0, n_real) within the layer
  // thickness L(reach) of the deletion plane, at x + L along the outflow direction. Returns the
  // number of ghosts. A real particle beyond the deletion plane (one that crossed it during a
  // step, awaiting the next remove()) gets no ghost. Throws std::invalid_argument if reach is
  // not finite and > 0.
  // With `accept`, a ghost whose position it rejects is not made (a driver drops the copies that
  // an inclined wall crossing the exit would put inside a body; called at make time only).
  std::size_t make_ghosts(ParticleSet<Dim>& particles, std::size_t n_real, double reach,
                          const std::function<bool(const Vec<Dim>&)>& accept = {});

  // Refreshes the ghosts from their parents (every field, position shifted by L). No
  // allocation. Throws std::logic_error if the set no longer holds the block make_ghosts wrote.
  void update(ParticleSet<Dim>& particles) const;

  // Layer thickness for a given reach: the smallest multiple of spec.row_spacing >= reach.
  double layer(double reach) const;
  double exit_plane() const { return exit_; }  // x_exit
  // True if x lies beyond the deletion plane (remove() would delete a real particle there).
  bool is_beyond(const Vec<Dim>& x) const { return beyond(x); }
  // Signed distance of x beyond the deletion plane (> 0: beyond).
  double beyond_by(const Vec<Dim>& x) const { return sign_ * (x[spec_.axis] - exit_); }
  std::size_t size() const { return parent_.size() + departed_.size(); }
  std::size_t offset() const { return offset_; }  // index of the first ghost
  std::span<const std::size_t> parents() const { return parent_; }
  const OutflowSpec<Dim>& spec() const { return spec_; }
  // The clock of the departed particles' positions. Set it to the evaluation time before
  // make_ghosts and update, and to the step's time before remove.
  void set_time(double t) { time_ = t; }
  std::size_t departed() const { return departed_.size(); }
  // The departed particles as a restart needs them: every field at departure, with x holding
  // x_ref, the position at t = 0 of the straight path x_ref + v t (in the ghost block, x is that
  // path at the clock). restore_departed puts them back (a restarted run is then bit for bit).
  const ParticleSet<Dim>& departed_state() const { return departed_; }
  void restore_departed(ParticleSet<Dim> departed);

 private:
  bool departs(const ParticleSet<Dim>& p, std::size_t i) const {
    return spec_.departure_mach >= 0.0
           && sign_ * p.v[i][spec_.axis] >= spec_.departure_mach * p.cs[i];
  }
  Vec<Dim> departed_position(std::size_t g) const {
    return departed_.x[g] + time_ * departed_.v[g];
  }
  void depart(const ParticleSet<Dim>& particles, std::size_t i);
  // Drops the departed that are a layer L beyond the plane, or where accept rejects them.
  void prune_departed(double L, const std::function<bool(const Vec<Dim>&)>& accept);
  bool beyond(const Vec<Dim>& x) const { return sign_ * (x[spec_.axis] - exit_) > 0.0; }

  OutflowSpec<Dim> spec_;
  double sign_ = 1.0;  // +1: flow leaves along +axis
  double exit_ = 0.0;
  // The copies' shift of the last make_ghosts: signed L along the axis, the slope's rounded
  // tangential part across it.
  Vec<Dim> shift_ = Vec<Dim>::Zero();
  std::size_t offset_ = 0;
  std::vector<std::size_t> parent_;
  std::vector<std::uint8_t> keep_;  // scratch of remove() and prune_departed(), grows only
  double time_ = 0.0;
  ParticleSet<Dim> departed_;  // state at departure, x = x_ref
  std::size_t copies_ = 0;     // the block: copies_ copies, then the departed
};

}  // namespace shockbench::solver
