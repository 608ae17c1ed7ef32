#pragma once
// The time-stepping driver: owns the particles, the scheme and the boundaries, and advances them
// with a global time step. One force evaluation per step:
//
//   boundary crossings (wall reflection every step; periodic wrap at each rebuild)
//   neighbour rebuild when a particle moved beyond the skin (or after an output: see below):
//     sort the real particles by cell, make the wall ghosts, build the lists over all particles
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
// Restarts: every quantity that survives a step lives in the ParticleSet or in RunState, and the
// step after each output (sync_point()) always rebuilds the neighbour lists. A run restarted from
// a snapshot written at a sync point therefore repeats the uninterrupted run bit for bit.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <shockbench/solver/box_walls.hpp>
#include <shockbench/solver/cell_list.hpp>
#include <shockbench/solver/density.hpp>
#include <shockbench/solver/diagnostics.hpp>
#include <shockbench/solver/forces.hpp>
#include <shockbench/solver/integrator.hpp>
#include <shockbench/solver/particle_set.hpp>
#include <shockbench/solver/scheme.hpp>
#include <shockbench/solver/time_step.hpp>
#include <shockbench/solver/wall_spec.hpp>

namespace shockbench::solver {

struct SimulationOptions {
  Integrator integrator = Integrator::leapfrog_kdk;
  double skin = 0.15;    // relative Verlet skin of the neighbour lists
  double dt_max = 1e30;  // cap on the time step (e.g. output spacing / 2)
};

// The state of the integrator between steps, beside the particles: what a restart needs.
struct RunState {
  std::int64_t step = 0;
  double time = 0.0;
  double dt_next = 0.0;                      // the step the last evaluation allows
  double dt_last = 0.0;                      // the previous step (d(div v)/dt uses it)
  std::array<double, 3> boundary_impulse{};  // I of the momentum balance (first Dim entries)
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
};

template <int Dim>
class Simulation {
 public:
  // A new run: evaluates densities and forces of the initial state (t = 0).
  Simulation(ParticleSet<Dim> particles, WallSpec<Dim> boundary, Scheme scheme,
             SimulationOptions options = {});
  // A restart: particles and state as written at a sync point; no evaluation (the stored rates
  // are the ones the uninterrupted run would use).
  Simulation(ParticleSet<Dim> particles, WallSpec<Dim> boundary, Scheme scheme,
             SimulationOptions options, RunState state, ConservedTotals<Dim> initial_totals);

  // One step of min(dt_next, dt_max, t_stop - time); ends exactly at t_stop when it is the limit.
  StepReport step(double t_stop);
  // Steps until time() == t_end exactly, calling observer after every step.
  void run_until(double t_end, const std::function<void(const StepReport&)>& observer = {});
  // Marks an output time: the next step rebuilds the neighbour lists (see header comment).
  void sync_point() { force_rebuild_ = true; }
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
  const WallSpec<Dim>& boundary() const { return boundary_; }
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

 private:
  void evaluate(double dt_since_previous, StepReport& report);
  void rebuild(StepReport& report);
  void kick_drift_kick(double dt, StepReport& report);
  void predictor_corrector(double dt, StepReport& report);
  void track_conservation();
  Vec<Dim> total_force() const;
  Vec<Dim> total_momentum() const;

  ParticleSet<Dim> particles_;
  std::size_t n_real_ = 0;
  WallSpec<Dim> boundary_;
  Scheme scheme_;
  SimulationOptions options_;
  RunState state_;
  double support_ = 2.0;

  CellList<Dim> cells_;
  NeighbourList list_;
  WallGhosts<Dim> ghosts_;
  std::vector<Vec<Dim>> x_at_build_;
  std::vector<double> h_at_build_, reach_;
  bool force_rebuild_ = true;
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
