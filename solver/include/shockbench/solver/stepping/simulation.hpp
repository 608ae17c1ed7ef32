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
// The parts: BoundaryBlocks (boundary_blocks.hpp: the blocks and the open-boundary exchange),
// NeighbourListLifetime (neighbour_list_lifetime.hpp: when the lists are rebuilt), the
// ConservationLedger (conservation_ledger.hpp: the balances) and the integrators
// (time_integrators.hpp beside simulation.cpp); Simulation drives them through each step.
//
// Restarts: every quantity that survives a step lives in the ParticleSet or in RunState, and the
// step after each output (sync_point()) always rebuilds the neighbour lists. A run restarted from
// a snapshot written at a sync point therefore repeats the uninterrupted run bit for bit.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/parallel/domain_decomposition.hpp>
#include <shockbench/solver/stepping/boundary_blocks.hpp>
#include <shockbench/solver/stepping/conservation_ledger.hpp>
#include <shockbench/solver/stepping/integrator.hpp>
#include <shockbench/solver/stepping/integrator_scratch.hpp>
#include <shockbench/solver/stepping/neighbour_list_lifetime.hpp>
#include <shockbench/solver/stepping/run_state.hpp>
#include <shockbench/solver/stepping/timeline.hpp>

namespace shockbench::solver {

struct SimulationOptions {
  Integrator integrator = Integrator::leapfrog_kdk;
  double skin = 0.15;    // relative Verlet skin of the neighbour lists
  double dt_max = 1e30;  // cap on the time step (e.g. output spacing / 2)
  // Outflow removals wait for a rebuild the lists need anyway (exchange_open_boundaries() in
  // simulation.cpp). Off: every particle beyond an exit plane is removed at the start of the
  // next step. Runs that regularize turn it off, because waiting particles transferred onto the
  // lattice spoil the plateau behind an exit (docs/design-notes.md). A case can turn it off
  // (Run: defer_removals); the wedge's case file does, and says why.
  bool defer_removals = true;
  // Ranks to decompose the run over (domain_decomposition.hpp); null or one rank: none. Every
  // rank passes the whole initial (or restart) set and keeps its share. Open faces, bodies and
  // remaps are not decomposed yet (the constructor refuses them).
  const Communicator* comm = nullptr;
  double rebalance_threshold = 0.05;  // imbalance that makes the domains be cut again
  // Individual time steps (time_bins.hpp, docs/individual-time-steps.md): each particle on its
  // own power-of-two bin of the longest step, at most bin_limit bins coarser than any
  // neighbour's; a sync point is every t_stop passed to step(). Leapfrog only, one rank, no
  // open faces, bodies, corner fix or remaps (the constructor refuses the rest). wake_up off
  // lets a blast run into sleeping gas: the negative control of the tests, nothing else.
  bool individual_steps = false;
  int bin_limit = 2;
  bool wake_up = true;
};

template <int Dim>
class Simulation {
 public:
  // A new run: evaluates densities and forces of the initial state (t = 0).
  Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
             SimulationOptions options = {});
  // A restart: particles and state as written at a sync point; no evaluation (the stored rates
  // are the ones the uninterrupted run would use).
  // With an inflow, the buffer resumes from state.inflow_rows_joined and inflow_rows_made at
  // state.time (rows_made 0, as in older restart files: as many rows as the clock asks for).
  Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
             SimulationOptions options, RunState state, ConservedTotals<Dim> initial_totals);

  // One step of min(dt_next, dt_max, t_stop - time); ends exactly at t_stop when it is the limit.
  StepReport step(double t_stop);
  // Steps until time() == t_end exactly, calling observer after every step.
  void run_until(double t_end, const std::function<void(const StepReport&)>& observer = {});
  // Marks an output time: the next step rebuilds the neighbour lists (see header comment).
  void sync_point() { lists_.force_rebuild(true); }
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
  // The box and the kind of each of its faces.
  const BoxFaces<Dim>& box_faces() const { return blocks_.box_faces(); }
  // Everything about the boundaries: the box faces, inflow, outflows, bodies, corner switch.
  const BoundarySpec<Dim>& boundary_spec() const { return blocks_.spec(); }
  // Net flux F_in - F_out through the open faces so far (zero without open faces).
  ConservedTotals<Dim> net_flux() const { return ConservationLedger<Dim>::net_flux(state_); }
  std::size_t particles_joined() const { return blocks_.particles_joined(); }
  std::size_t particles_removed() const { return blocks_.particles_removed(); }
  double corner_fix_energy() const { return ledger_.corner_fix_energy(); }
  const SimulationOptions& options() const { return options_; }
  const ConservedTotals<Dim>& initial_totals() const { return ledger_.initial(); }
  ConservedTotals<Dim> totals() const;  // over every rank when decomposed (collective)
  // Largest |error| over the run so far (relative, as in conservation_errors); the momentum
  // error is that of the balance P - P0 - I.
  const ConservationErrors<Dim>& worst_errors() const { return ledger_.worst(); }
  // Sum of |signed relative change| of every remap so far (mass, momentum per axis, energy).
  const ConservationErrors<Dim>& remap_drift() const { return ledger_.remap_drift(); }
  std::size_t remaps() const { return ledger_.remaps(); }
  // The boundary impulse I (see the header comment).
  const Vec<Dim>& boundary_impulse() const { return ledger_.impulse(); }
  double mean_neighbours() const;
  std::size_t neighbour_rebuilds() const { return lists_.rebuilds(); }
  // The outflows' departed particles (outflow.hpp, departed_state), one set per outflow in the
  // spec's order. A restart that should repeat the run bit for bit passes them back to
  // restore_departed before its first step (throws std::invalid_argument if the count of sets
  // differs from the outflows'); write_snapshot stores them in a restart file
  // (Snapshot::departed). A restart without them refills the departed layer within L / v_n of
  // the exits and differs from the uninterrupted run there.
  std::vector<ParticleSet<Dim>> departed() const { return blocks_.departed(); }
  void restore_departed(std::vector<ParticleSet<Dim>> departed);
  // The counts and extremes the run reports (run_state.hpp); a restart passes the interrupted
  // run's back before its first step.
  RunTallies<Dim> tallies() const;
  void restore_tallies(const RunTallies<Dim>& tallies);

  // Decomposed runs (SimulationOptions::comm). n_real() and particles() are this rank's owned
  // particles; these are collective: every rank calls them.
  bool decomposed() const { return domain_.has_value(); }
  const DomainDecomposition<Dim>* decomposition() const { return domain_ ? &*domain_ : nullptr; }
  std::size_t n_global() const;
  // The real particles of every rank on rank 0, in id order (a serial run: a copy of the reals
  // in their own order); empty on the other ranks.
  ParticleSet<Dim> gathered() const;
  // The signal velocity of each real particle at the last evaluation, which the first bins of
  // individual time steps read: a restart file keeps them, and a restart gives them back
  // (restore_signal_velocities throws std::invalid_argument unless there is one per real).
  std::span<const double> signal_velocities() const;
  void restore_signal_velocities(std::vector<double> v_sig);
  // This rank's block of the id order (DomainDecomposition::id_block), for a snapshot the ranks
  // write together; a serial run's block is a copy of its reals, rows [0, n_real).
  IdBlock<Dim> id_block() const;

 private:
  void start(BoundarySpec<Dim> boundary, double time, std::int64_t rows_joined);
  // Individual time steps (simulation_individual.cpp): a timeline from now to t_stop, and one
  // step on it.
  void open_timeline(double t_stop);
  // The limiter over the reals marked in ending_, which begin a step at tick `now`, against
  // their neighbours in `list`.
  void limit_bins(Tick now, const NeighbourList& list);
  StepReport individual_step(double t_stop);
  // The pair clocks and the listed reals in mid-step of the evaluation at timeline_.next
  // (ForceWorkspace::clocks), or none outside a timeline.
  void prepare_pair_kicks();
  // After the new bins and the wake-up: the pairs kicked now whose next interval is not the one
  // assumed are kicked by the difference (revise_pair_kicks).
  void revise_kicks();
  // Sum of m times the velocity each real drifts with (Timeline::v_half).
  Vec<Dim> drift_momentum() const;
  void evaluate(double dt_since_previous, StepReport& report);
  void rebuild(StepReport& report);
  void make_boundary_blocks(StepReport& report);
  void exchange_open_boundaries(StepReport& report);
  void corner_fix(StepReport& report);
  void decompose(const BoundarySpec<Dim>& boundary);
  // Throws on every rank when check_finite_and_positive fails on any (the first failing rank's
  // message).
  void check_everywhere() const;

  ParticleSet<Dim> particles_;
  std::size_t n_real_ = 0;
  Scheme scheme_;
  SimulationOptions options_;
  RunState state_;
  double support_ = 2.0;
  double eval_time_ = 0.0;  // the time of the positions the evaluation sees
  BoundaryBlocks<Dim> blocks_;
  NeighbourListLifetime<Dim> lists_;
  ConservationLedger<Dim> ledger_;
  IntegratorScratch<Dim> scratch_;
  Timeline<Dim> timeline_;
  std::vector<std::uint8_t> ending_;          // per real: 1 its step ends now, 2 woken, 0 neither
  std::vector<std::uint32_t> active_;         // the reals the evaluation updates (individual steps)
  std::vector<double> dt_each_;               // and each one's time since its previous evaluation
  std::vector<std::uint32_t> asleep_;         // the reals in mid-step (individual steps)
  std::vector<std::uint8_t> row_flags_;       // per real: scratch of the pair kicks' row lists
  std::vector<std::uint32_t> revision_rows_;  // the reals revise_kicks sums over
  NeighbourList start_list_;                  // the limiter's neighbours at the start of a timeline
  DensityWorkspace<Dim> density_work_;
  ForceWorkspace<Dim> force_work_;
  std::optional<DomainDecomposition<Dim>> domain_;
};

}  // namespace shockbench::solver
