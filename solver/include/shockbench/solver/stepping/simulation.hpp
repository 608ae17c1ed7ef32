#pragma once
// The time-stepping driver: owns the particles, the scheme and the boundaries, and advances them
// with a global time step. One force evaluation per step:
//
//   boundary crossings (wall reflection every step; periodic wrap at each rebuild)
//   neighbour rebuild when the particles moved apart by more than the skin, or a parent of a
//   boundary image moved by more than it (or after an output: see below): sort the real
//   particles by cell if 8 steps have passed, make the wall ghosts, build the lists over all
//   particles
//   density pass (h solve) -> equation of state -> switches -> ghosts take their parents' fields
//   force pass -> time step for the next step
//
// Conservation of mass, momentum and energy over the real particles is measured after every
// step. Walls exert forces (through their ghosts) and reflect strays, so the momentum balance is
// P(t) - P(0) - I(t) = 0, with I the impulse the boundaries gave: the integral of the total
// force sum_i m_i a_i (which only ghost pairs leave nonzero, the real-real pairs cancelling
// exactly) with the integrator's own quadrature, plus the momentum of every reflection. In a
// periodic box I stays at round-off. A NaN, an infinity or a negative density or energy stops the
// run with an InvalidParticleError naming the particle id, the field, the step and the time.
//
// Open boundaries and bodies (boundary_spec.hpp). Particles join from the inflow buffer and
// leave through the outflows at the start of a step, when a buffer row has reached the face or a
// real particle is beyond an exit plane (no integrator scratch is alive then); the step rebuilds
// the lists. Joined particles start with a = 0 and du/dt = 0 (the inflow state is uniform).
// Boundary blocks, in the order of inflow.hpp except that the outflow layer comes after the
// polygon images and gets none itself, and its copies that would land inside a body are dropped
// (an inclined wall crossing the exit, like the wedge's ramp, would put shifted copies inside the
// body; their extra density blocked the post-shock flow at the exit for theta = 30 deg):
//   reals | inflow buffer | polygon images (parents: reals, buffer) | outflow layers | box images
// Balance with open faces: M - M0 = F_in - F_out (the mass of the joined and removed particles),
// P - P0 - I = F_in - F_out likewise, and E - E0 - W = F_in - F_out, with W the work of the
// boundary blocks on the reals, sum m (v . a + du/dt) (which real-real pairs cancel) integrated
// with the integrator's quadrature: it carries the p v A of the inflow and outflow pressure.
// The corner fix (corner_fix.hpp) acts at the start of each step, on the full-step v and u with
// the last evaluation's rho and p (inside the evaluation the closing kick would overwrite it). It
// is not conservative; its energy change is added to W and its momentum change to I, so the
// balances stay a check of the scheme (the energy reported apart in corner_fix_energy()).
//
// Restarts: every quantity that survives a step lives in the ParticleSet or in RunState, and the
// step after each output (sync_point()) always rebuilds the neighbour lists. A run restarted from
// a snapshot written at a sync point therefore repeats the uninterrupted run bit for bit.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/boundaries/polygon_walls.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/hydro/time_step.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>
#include <shockbench/solver/stepping/diagnostics.hpp>
#include <shockbench/solver/stepping/integrator.hpp>

namespace shockbench::solver {

struct SimulationOptions {
  Integrator integrator = Integrator::leapfrog_kdk;
  double skin = 0.15;    // relative Verlet skin of the neighbour lists
  double dt_max = 1e30;  // cap on the time step (e.g. output spacing / 2)
  // Outflow removals wait for a rebuild the lists need anyway (exchange_open_boundaries() in
  // simulation.cpp). Off: every particle beyond an exit plane is removed at the start of the next
  // step. Runs that regularize turn it off: with waiting particles transferred onto the lattice the
  // wedge's plateau under rsph came out -2.7% instead of -0.5% (resolution 50; not explained).
  // A case can turn it off (Run: defer_removals); the wedge's case file does, and says why.
  bool defer_removals = true;
};

// The state of the integrator between steps, beside the particles: what a restart needs.
struct RunState {
  std::int64_t step = 0;
  double time = 0.0;
  double dt_next = 0.0;                      // the step the last evaluation allows
  double dt_last = 0.0;                      // the previous step (d(div v)/dt uses it)
  std::array<double, 3> boundary_impulse{};  // I of the momentum balance (first Dim entries)
  // Open boundaries (zero without): inflow rows joined, and the net flux F_in - F_out.
  std::int64_t inflow_rows_joined = 0;
  double net_mass = 0.0, net_kinetic = 0.0, net_thermal = 0.0;
  std::array<double, 3> net_momentum{};
  double boundary_work = 0.0;  // W of the energy balance (see the header comment)
};

struct StepReport {
  std::int64_t step = 0;
  double time = 0.0;
  double dt = 0.0;
  TimeStepCriterion limiter = TimeStepCriterion::courant;
  bool rebuilt = false;
  std::size_t ghosts = 0;
  std::size_t reflections = 0;
  std::size_t density_retries = 0;  // rebuilds because h outgrew the lists
  std::size_t joined = 0;           // particles that joined from the inflow buffer
  std::size_t removed = 0;          // particles removed at the outflows
  std::size_t corner_resets = 0;    // particles the corner fix reset
};

template <int Dim>
class Simulation {
 public:
  // A new run: evaluates densities and forces of the initial state (t = 0).
  Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
             SimulationOptions options = {});
  // A restart: particles and state as written at a sync point; no evaluation (the stored rates
  // are the ones the uninterrupted run would use).
  // With an inflow, the buffer resumes from state.inflow_rows_joined at state.time.
  Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
             SimulationOptions options, RunState state, ConservedTotals<Dim> initial_totals);

  // One step of min(dt_next, dt_max, t_stop - time); ends exactly at t_stop when it is the limit.
  StepReport step(double t_stop);
  // Steps until time() == t_end exactly, calling observer after every step.
  void run_until(double t_end, const std::function<void(const StepReport&)>& observer = {});
  // Marks an output time: the next step rebuilds the neighbour lists (see header comment).
  void sync_point() {
    force_rebuild_ = true;
    sort_due_ = true;
  }
  // Replaces the real particles between two steps (a regularization, regularize.hpp): drops the
  // ghosts and the lists, re-evaluates densities and forces of the new set (d(div v)/dt = 0, as
  // at a start) and keeps RunState. The totals' change (new minus old) is the remap's own drift:
  // it is added to remap_drift() and the integrator's reference totals move by it, so
  // worst_errors() keeps measuring the integrator (and boundaries) alone. Returns the signed
  // relative change (as conservation_errors). Throws std::invalid_argument for an empty or
  // inconsistent set.
  ConservationErrors<Dim> remap(ParticleSet<Dim> particles);

  const ParticleSet<Dim>& particles() const { return particles_; }
  std::size_t n_real() const { return n_real_; }
  const RunState& state() const { return state_; }
  double time() const { return state_.time; }
  const Scheme& scheme() const { return scheme_; }
  const BoxFaces<Dim>& box_faces() const { return spec_.box_faces; }
  const BoundarySpec<Dim>& boundary_spec() const { return spec_; }
  // Net flux F_in - F_out through the open faces so far (zero without open faces).
  ConservedTotals<Dim> net_flux() const;
  std::size_t particles_joined() const { return joined_; }
  std::size_t particles_removed() const { return removed_; }
  double corner_fix_energy() const { return corner_energy_; }
  const SimulationOptions& options() const { return options_; }
  const ConservedTotals<Dim>& initial_totals() const { return initial_; }
  ConservedTotals<Dim> totals() const { return conserved_totals(particles_, n_real_); }
  // Largest |error| over the run so far (relative, as in conservation_errors); the momentum
  // error is that of the balance P - P0 - I.
  const ConservationErrors<Dim>& worst_errors() const { return worst_; }
  // Sum of |signed relative change| of every remap so far (mass, momentum per axis, energy).
  const ConservationErrors<Dim>& remap_drift() const { return remap_drift_; }
  std::size_t remaps() const { return remaps_; }
  // The boundary impulse I (see the header comment).
  const Vec<Dim>& boundary_impulse() const { return impulse_; }
  double mean_neighbours() const;
  std::size_t neighbour_rebuilds() const { return rebuilds_; }
  // The outflows' departed particles (outflow.hpp, departed_state), one set per outflow in the
  // spec's order. A restart that should repeat the run bit for bit passes them back to
  // restore_departed before its first step (throws std::invalid_argument if the count of sets
  // differs from the outflows'); write_snapshot stores them in a restart file
  // (Snapshot::departed). A restart without them refills the departed layer within L / v_n of
  // the exits and differs from the uninterrupted run there.
  std::vector<ParticleSet<Dim>> departed() const;
  void restore_departed(std::vector<ParticleSet<Dim>> departed);

 private:
  void evaluate(double dt_since_previous, StepReport& report);
  void rebuild(StepReport& report);
  void kick_drift_kick(double dt, StepReport& report);
  void predictor_corrector(double dt, StepReport& report);
  void track_conservation();
  void exchange_open_boundaries(StepReport& report);
  void make_boundary_blocks(StepReport& report);
  void update_boundary_blocks();
  bool blocks_in_place() const;
  void open_blocks(double time, std::int64_t rows_joined);
  std::size_t reflect_all(StepReport* report);
  void corner_fix(StepReport& report);
  double boundary_power(const std::vector<Vec<Dim>>* velocities) const;
  Vec<Dim> total_force() const;
  Vec<Dim> total_momentum() const;

  ParticleSet<Dim> particles_;
  std::size_t n_real_ = 0;
  BoundarySpec<Dim> spec_;
  Scheme scheme_;
  SimulationOptions options_;
  RunState state_;
  double support_ = 2.0;

  CellList<Dim> cells_;
  NeighbourList list_;
  WallGhosts<Dim> ghosts_;
  std::optional<InflowBuffer<Dim>> buffer_;
  std::vector<OutflowBoundary<Dim>> outflows_;
  PolygonWallGhosts polygon_ghosts_;   // 2D only
  std::vector<BodyOutline> outlines_;  // of spec_.bodies, for the reflections after each drift
  std::size_t box_offset_ = 0;         // index of the first box-face image (n_real_ if no blocks)
  double eval_time_ = 0.0;             // the time of the positions the evaluation sees
  std::size_t joined_ = 0, removed_ = 0;
  double corner_energy_ = 0.0;
  std::vector<double> h_at_build_, reach_;
  bool force_rebuild_ = true;
  // The lists' drift at the last evaluation (CellList::Drift; 0 and infinity right after a
  // rebuild) and its growth since the one before: exchange_open_boundaries() predicts from them
  // whether the next evaluation rebuilds.
  double drift_spread_ = 0.0, drift_growth_ = 0.0;
  double drift_anchored_ = 0.0, drift_anchored_growth_ = 0.0;
  double drift_slack_ = std::numeric_limits<double>::infinity();
  // Sorting by cell keeps the loops' memory access local; particles move a fraction of h per
  // step, so a sort every kSortInterval steps keeps nearly all of that. The schedule depends
  // only on steps since a start or a sync point, both of which sort: restarts stay bit for bit.
  static constexpr std::int64_t kSortInterval = 8;
  bool sort_due_ = true;
  std::int64_t last_sort_step_ = 0;
  std::size_t rebuilds_ = 0;
  DensityWorkspace<Dim> density_work_;
  ForceWorkspace<Dim> force_work_;
  // Integrator scratch (values within one step only; never survives a step).
  std::vector<Vec<Dim>> x0_, v0_;
  std::vector<double> u0_;

  ConservedTotals<Dim> initial_;
  ConservationErrors<Dim> worst_;
  Vec<Dim> impulse_ = Vec<Dim>::Zero();
  ConservationErrors<Dim> remap_drift_;
  std::size_t remaps_ = 0;
};

}  // namespace shockbench::solver
