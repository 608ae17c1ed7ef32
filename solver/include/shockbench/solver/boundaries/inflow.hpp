#pragma once
// Supersonic inflow through one face of the box (docs/method.md sec. 5): a buffer of lattice
// particles at the inflow state upstream of the face, advected rigidly at the inflow speed. Buffer
// particles are neighbours only (the density and force loops read them as they read ghosts; their
// fields stay at the inflow state and are never integrated). A buffer row whose position reaches
// the face (x >= x_in for a lower-face inflow) becomes fluid at the next refill: it is appended to
// the real particles with its lattice position and the inflow state, and new rows enter at the
// upstream end.
//
// Lattice. The buffer continues the fluid's initial lattice (make_lattice) upstream, row for row:
// buffer row n = 0, 1, 2, ... lies at the grid index -1 - n along the inflow axis (lower face) or
// rows + n (upper face), with the same transverse grid points (and, for close-packed lattices,
// the same parity rule). At time t, row n is at distance
//   delta_n(t) = (n + 1/2) d - V t
// upstream of the face (d the row spacing along the axis, V the inflow speed). Positions are
// evaluated from this formula, never accumulated, so the refill keeps the lattice phase exactly:
// the buffer and the fluid that came from it form one lattice x0 + V t + k d with no gap and no
// overlap, however many steps were taken.
//
// Rows present: after each refill every row with delta_n > 0 (not yet crossed) whose cell reaches
// into the slab of thickness `depth` upstream of the face (delta_n - d/2 < depth). Between refills
// the buffer keeps its rows and moves downstream, so the slab thins by V times the time since the
// last refill: choose depth >= support * h + V * (longest time between refills), e.g. the reach of
// the neighbour lists (support * h * (1 + skin)) when refilling at every list rebuild.
//
// Ids: a buffer particle carries the id it will keep as a fluid particle, first_id + (its number
// in lattice order counted from the first buffer row); ids are non-negative, unique and never
// reused, and mirror ghosts of buffer particles (box_walls.hpp) get unique negative ids.
//
// Storage: the buffer owns no particles; append() writes its rows into the caller's
// ParticleSet as one contiguous block after the real particles.
//
// Layout and call order of every boundary block (inflow, outflow, polygon walls, box walls).
// Each block is appended at the end of the set by its own call, and each ghost maker takes as
// parents everything before it, so the buffer and the outflow layer get wall images too:
//   [0, n_real)       real (fluid) particles: the only ones integrated and written out
//   inflow buffer     InflowBuffer::append           neighbours only, fields fixed
//   outflow layer     OutflowBoundary::make_ghosts   parents: the reals
//   polygon images    PolygonWallGhosts::make        parents: all of the above
//   box-face images   WallGhosts::make               parents: all of the above; must be last
//                                                    (its update() wants its block at the end)
// At a rebuild (the particle indices change), after the drift:
//   reflect_at_walls(p, n_real, spec); reflect_out_of_bodies(p, n_real, bodies);
//   n_real -= outflow.remove(p, n_real).particles;     // erases [n_real, end) too
//   buffer.advance(dt);
//   n_real += buffer.refill(p, n_real).particles;      // joined rows become reals
//   ... sort the reals by cell if wanted (nothing else is in the set yet) ...
//   buffer.append(p);
//   outflow.make_ghosts(p, n_real, reach);
//   walls.make(p, p.size(), bodies, reach);
//   box_ghosts.make(p, p.size(), spec, reach);
// with spec's inflow and outflow faces FaceKind::open, and a face that a polygon wall replaces
// (the floor of the step) open too: WallGhosts rejects parents beyond a wall face.
// Between rebuilds (same particles, same order), before the density loop:
//   buffer.advance(dt); buffer.update(p);              // the block moves to the new time
//   outflow.update(p); walls.update(p); box_ghosts.update(p, n_before_box_ghosts);
// After the density loop and the equation of state (and apply_corner_fix, if on), so the ghosts
// carry their parents' new fields, the same three updates in block order. The density and force
// loops run over [0, n_real) with neighbours among all particles. A driver that rebuilds every
// step can call advance(p, n_real, dt) = advance(dt), refill, append.
// Conservation: M(t) = M0 + sum of refill fluxes - sum of outflow.remove fluxes (likewise
// momentum and energy, boundary_flux.hpp).
// Ids: reals and buffer particles >= 0; outflow and polygon images < 0; box-wall images of
// ghosts (parents with negative ids) come out >= 0, since wall_ghost_id assumes a parent id >= 0.
//
// Only the supersonic case is treated (nothing propagates upstream through the face), so the
// normal inflow speed must exceed the sound speed.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <shockbench/solver/boundaries/boundary_flux.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/kernels/cubic_spline.hpp>

namespace shockbench::solver {

// The gas fed in; all in code units.
struct InflowState {
  // Defaults: the Mach 3 wind tunnel (docs/method.md sec. 4.1), gamma = 1.4.
  double rho = 1.4;               // density, > 0
  double u = 1.7857142857142858;  // specific internal energy, >= 0: p / ((gamma - 1) rho)
  double p = 1.0;                 // pressure, >= 0, consistent with rho and u (equation of state)
  double cs = 1.0;                // sound speed, >= 0
  double speed = 3.0;             // velocity normal to the face, into the domain, > cs (supersonic)
  double alpha = 1.0;             // artificial-viscosity parameter of buffer particles, >= 0
};

template <int Dim>
struct InflowSpec {
  // The fluid's initial lattice (make_lattice(...).geometry): type, region, rows and spacings.
  LatticeGeometry<Dim> lattice;
  int axis = 0;  // the inflow face is normal to this axis
  // 0: the face is lattice.lo[axis], flow along +axis; 1: lattice.hi[axis], flow along -axis.
  int side = 0;
  InflowState state;
  double depth = 0.0;  // buffer thickness upstream of the face (length), >= kernel_support * h
  double eta = CubicSpline::default_eta;         // h = eta * lattice.mean_spacing(), > 0
  double kernel_support = CubicSpline::support;  // support radius in units of h, > 0
  std::int64_t first_id = 0;     // id of the first particle to join, >= 0; later ones count up
  std::uint8_t level = 0;        // smoothing-length level of the buffer particles
  double start_time = 0.0;       // clock at construction (the lattice is in place at t = 0)
  std::int64_t rows_joined = 0;  // rows already joined (a restart), >= 0
  // Rows made so far (a restart: the buffer then holds exactly the interrupted run's rows, whose
  // upstream end only moves at a refill); 0: as many as the clock asks for.
  std::int64_t rows_made = 0;
};

template <int Dim>
class InflowBuffer {
 public:
  // Throws std::invalid_argument naming the parameter if the spec is out of range.
  explicit InflowBuffer(const InflowSpec<Dim>& spec);

  // Advances the clock by dt >= 0 (compensated summation: the clock is the exact sum of the
  // steps to round-off of one addition, however many there are). Moves nothing by itself.
  void advance(double dt);
  // Sets the clock to t (the driver's own time, to keep one clock; or a restart with
  // InflowSpec.rows_joined). Rows that have joined stay joined.
  void set_time(double t);

  // Erases particles [n_real, size()), then appends every buffer row that has reached the face
  // as real particles at [n_real, n_real + joined) (lattice positions, inflow state, fresh ids),
  // and adds rows at the upstream end of the buffer. Returns the joined particles and their
  // totals (the inflow flux since the last refill). The buffer block itself is written by
  // append(). Throws std::invalid_argument if n_real > particles.size().
  BoundaryFlux<Dim> refill(ParticleSet<Dim>& particles, std::size_t n_real);

  // Appends the buffer block (size() particles) at the end of the set and remembers where.
  void append(ParticleSet<Dim>& particles);

  // Rewrites the block append() wrote at the current time: positions from the lattice formula,
  // every other field the inflow state. No allocation. Throws std::logic_error if the block is
  // no longer in the set.
  void update(ParticleSet<Dim>& particles) const;

  // advance(dt), refill(particles, n_real), append(particles).
  BoundaryFlux<Dim> advance(ParticleSet<Dim>& particles, std::size_t n_real, double dt);

  // True if, at the current clock, refill() would turn at least one row into fluid (the first
  // row's position has reached the face; the same test as refill's).
  bool row_ready() const;

  std::size_t size() const;  // buffer particles in the block (fixed between refills)
  std::size_t offset() const { return offset_; }  // index of the block's first particle
  double time() const { return time_ + compensation_; }
  std::int64_t rows_joined() const { return first_row_; }
  std::int64_t rows_made() const { return end_row_; }  // rows [rows_joined, rows_made) wait
  std::int64_t next_id() const;                        // id of the next particle to join
  double face() const { return face_; }  // x_in, the position of the face along the axis
  double row_spacing() const { return d_; }
  std::size_t particles_in_row(std::int64_t row) const;
  double h() const { return h_; }
  double mass() const { return mass_; }
  const InflowSpec<Dim>& spec() const { return spec_; }

 private:
  double offset_of(std::int64_t row) const;    // V t - (row + 1/2) d
  double position_of(std::int64_t row) const;  // face + sign * offset_of(row), along the axis
  int parity_of(std::int64_t row) const;
  std::int64_t particles_before(std::int64_t row) const;
  void write_row(ParticleSet<Dim>& particles, std::size_t at, std::int64_t row) const;
  void extend_rows();

  InflowSpec<Dim> spec_;
  double face_ = 0.0;
  double sign_ = 1.0;  // +1: flow along +axis; -1: along -axis
  double d_ = 0.0;
  double h_ = 0.0;
  double mass_ = 0.0;
  double time_ = 0.0;
  double compensation_ = 0.0;
  std::int64_t first_row_ = 0;  // rows [first_row_, end_row_) are in the buffer
  std::int64_t end_row_ = 0;
  std::size_t offset_ = 0;
  // Transverse grid points of a row whose axis index has parity 0 or 1 (the same for cubic).
  std::array<std::vector<Vec<Dim>>, 2> transverse_;
};

}  // namespace shockbench::solver
