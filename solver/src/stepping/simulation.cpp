#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "stepping/time_integrators.hpp"

#include <shockbench/solver/boundaries/boundary_crossings.hpp>
#include <shockbench/solver/boundaries/corner_fix.hpp>
#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::solver {
namespace {

constexpr int kMaxDensityRetries = 8;

template <int Dim>
double largest_h(const ParticleSet<Dim>& p, std::size_t n) {
  double h = 0.0;
  for (std::size_t i = 0; i < n; ++i) h = std::max(h, p.h[i]);
  return h;
}

}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
                            SimulationOptions options)
    : particles_(std::move(particles)),
      n_real_(particles_.size()),
      scheme_(std::move(scheme)),
      options_(options),
      support_(support_of(scheme_.kernel)),
      lists_(support_of(scheme_.kernel), options.skin) {
  scheme_.validate();
  boundary.validate();
  particles_.check_consistent();
  if (n_real_ == 0) throw std::invalid_argument("simulation: no particles");
  if (!(options_.skin >= 0)) throw std::invalid_argument("simulation: skin must be >= 0");
  decompose(boundary);
  blocks_.open(std::move(boundary), 0.0, 0, 0, n_real_);
  state_.inflow_rows_made = blocks_.inflow_rows_made();
  initialise_switches(particles_, n_real_, scheme_);
  // A bad value must be reported with its particle, not as a failure of the neighbour search.
  // Within a run, step() checks at its end everything the next drift and evaluation read.
  check_everywhere();
  StepReport report;
  evaluate(0.0, report);
  ledger_.start(totals());
}

template <int Dim>
Simulation<Dim>::Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
                            SimulationOptions options, RunState state,
                            ConservedTotals<Dim> initial_totals)
    : particles_(std::move(particles)),
      n_real_(particles_.size()),
      scheme_(std::move(scheme)),
      options_(options),
      state_(state),
      support_(support_of(scheme_.kernel)),
      lists_(support_of(scheme_.kernel), options.skin) {
  scheme_.validate();
  boundary.validate();
  particles_.check_consistent();
  if (n_real_ == 0) throw std::invalid_argument("simulation: no particles");
  if (!(state_.dt_next > 0)) throw std::invalid_argument("restart: dt_next must be > 0");
  decompose(boundary);
  blocks_.open(std::move(boundary), state_.time, state_.inflow_rows_joined, state_.inflow_rows_made,
               n_real_);
  eval_time_ = state_.time;
  ledger_.resume(initial_totals, state_);
  if (domain_ && !domain_->comm().root()) ledger_.clear_impulse();  // counted once in all
  lists_.force_rebuild(false);
  check_everywhere();
}

template <int Dim>
void Simulation<Dim>::decompose(const BoundarySpec<Dim>& boundary) {
  if (options_.individual_steps) {
    if (options_.integrator != Integrator::leapfrog_kdk || boundary.extended()
        || boundary.corner_fix.options.enabled
        || (options_.comm != nullptr && options_.comm->parallel()))
      throw std::invalid_argument(
          "simulation: individual time steps need the leapfrog, one rank, and no open faces, "
          "bodies or corner fix yet");
    if (options_.bin_limit < 0 || options_.bin_limit > 8)
      throw std::invalid_argument("simulation: bin_limit " + std::to_string(options_.bin_limit)
                                  + " must be in [0, 8]");
  }
  if (options_.comm == nullptr || !options_.comm->parallel()) return;
  if (boundary.extended() || boundary.corner_fix.options.enabled) {
    throw std::invalid_argument(
        "simulation: open faces, bodies and the corner fix are not decomposed over MPI ranks yet "
        "(run on one rank)");
  }
  domain_.emplace(*options_.comm, boundary.box_faces.box, options_.rebalance_threshold);
  domain_->keep_own_share(particles_);
  n_real_ = particles_.size();
}

template <int Dim>
void Simulation<Dim>::check_everywhere() const {
  if (!domain_) {
    check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
    return;
  }
  std::string error;
  try {
    check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
  } catch (const InvalidParticleError& e) {
    error = e.what();
  }
  // Every rank stops, with the lowest failing rank's message (it names the particle's id).
  const Communicator& comm = domain_->comm();
  const double first = comm.min(error.empty() ? double(comm.size()) : double(comm.rank()));
  if (first < comm.size()) throw std::runtime_error(comm.broadcast(error, int(first)));
}

template <int Dim>
std::size_t Simulation<Dim>::n_global() const {
  if (!domain_) return n_real_;
  return static_cast<std::size_t>(domain_->comm().sum(static_cast<std::int64_t>(n_real_)));
}

template <int Dim>
ParticleSet<Dim> Simulation<Dim>::gathered() const {
  if (domain_) return domain_->gather(particles_, n_real_);
  ParticleSet<Dim> copy = particles_;
  copy.resize(n_real_);
  return copy;
}

template <int Dim>
IdBlock<Dim> Simulation<Dim>::id_block() const {
  if (domain_) return domain_->id_block(particles_, n_real_);
  IdBlock<Dim> block{particles_, 0, n_real_};
  block.particles.resize(n_real_);
  return block;
}

template <int Dim>
ConservedTotals<Dim> Simulation<Dim>::totals() const {
  ConservedTotals<Dim> t = conserved_totals(particles_, n_real_);
  if (!domain_) return t;
  std::array<double, Dim + 3> v{};
  v[0] = t.mass;
  for (int k = 0; k < Dim; ++k) v[1 + k] = t.momentum[k];
  v[Dim + 1] = t.kinetic;
  v[Dim + 2] = t.thermal;
  domain_->comm().sum(v);
  t.mass = v[0];
  for (int k = 0; k < Dim; ++k) t.momentum[k] = v[1 + k];
  t.kinetic = v[Dim + 1];
  t.thermal = v[Dim + 2];
  return t;
}

template <int Dim>
RunTallies<Dim> Simulation<Dim>::tallies() const {
  RunTallies<Dim> t;
  t.worst = ledger_.worst();
  t.remap_drift = ledger_.remap_drift();
  t.remaps = ledger_.remaps();
  t.neighbour_rebuilds = lists_.rebuilds();
  t.particles_joined = blocks_.particles_joined();
  t.particles_removed = blocks_.particles_removed();
  t.corner_fix_energy = ledger_.corner_fix_energy();
  return t;
}

template <int Dim>
void Simulation<Dim>::restore_tallies(const RunTallies<Dim>& tallies) {
  ledger_.restore(tallies);
  lists_.restore_rebuilds(tallies.neighbour_rebuilds);
  blocks_.restore_counts(tallies.particles_joined, tallies.particles_removed);
}

template <int Dim>
void Simulation<Dim>::restore_departed(std::vector<ParticleSet<Dim>> departed) {
  blocks_.restore_departed(std::move(departed));
  lists_.force_rebuild(true);
}

template <int Dim>
void Simulation<Dim>::make_boundary_blocks(StepReport& report) {
  // Images of every parent within the lists' reach of a boundary: none is missing until a parent
  // has moved by the slack (the rebuild rule in evaluate()).
  double largest = largest_h(particles_, n_real_);
  if (domain_) largest = domain_->comm().max(largest);
  const double reach = support_ * (1.0 + options_.skin) * largest;
  report.ghosts = blocks_.make(particles_, n_real_, eval_time_, reach);
}

template <int Dim>
void Simulation<Dim>::rebuild(StepReport& report) {
  const Box<Dim>& box = blocks_.box();
  particles_.resize(n_real_);  // drop the ghosts; they are made anew below
  wrap_periodic(particles_, n_real_, box);
  if (domain_) {
    // Particles move to their owners with the integrator's columns of this step.
    domain_->migrate(particles_, n_real_,
                     CarriedColumns<Dim>{{&scratch_.x0, &scratch_.v0}, {&scratch_.u0}});
  }
  if (lists_.sort_due(state_.step)) {
    // Sort the real particles by cell (locality), so that ghosts, made in parent order, follow;
    // the integrator's scratch (values of this step, per particle) must follow the sort too.
    lists_.sort_by_cell(particles_, box, state_.step, [this](std::span<const std::size_t> order) {
      scratch_.follow(order, n_real_);
      timeline_.follow(order);
    });
  }
  if (domain_) domain_->make_halo(particles_, n_real_, support_ * (1.0 + options_.skin));
  make_boundary_blocks(report);
  lists_.build(particles_, box);
  report.rebuilt = true;
}

template <int Dim>
void Simulation<Dim>::exchange_open_boundaries(StepReport& report) {
  // Removals wait for a rebuild the lists need anyway. Each one erases the boundary blocks and
  // so costs a rebuild, and the flow through the wind tunnel's exit crosses the deletion plane on
  // nearly every step (at 1/60, t = 1: 0.86 removals per step, against 0.43 rebuilds the skin
  // asks for). A real particle waiting beyond the plane moves on as it would as a departed ghost,
  // inside the layer: the wait ends once it is a kernel radius beyond.
  const bool rebuild_expected = !options_.defer_removals || lists_.rebuild_expected();
  const OpenExchange<Dim> x =
      blocks_.exchange(particles_, n_real_, state_.time, rebuild_expected, support_);
  if (!x.happened) return;
  if (x.inflow_rows_joined) {
    state_.inflow_rows_joined = *x.inflow_rows_joined;
    state_.inflow_rows_made = x.inflow_rows_made;
  }
  ConservationLedger<Dim>::book_flux(x.joined, x.removed, state_);
  report.joined = x.joined.particles;
  report.removed = x.removed.particles;
  lists_.force_rebuild(false);
}

template <int Dim>
void Simulation<Dim>::corner_fix(StepReport& report) {
  const CornerSwitch<Dim>& c = blocks_.spec().corner_fix;
  if (!c.options.enabled) return;
  const ConservedTotals<Dim> before = totals();
  for (const auto& corner : c.corners) {
    report.corner_resets +=
        apply_corner_fix(particles_, n_real_, corner, c.reference_entropy, scheme_.gamma, c.options)
            .reset;
  }
  ledger_.book_corner_fix(before, totals(), state_);
}

template <int Dim>
void Simulation<Dim>::evaluate(double dt_since_previous, StepReport& report) {
  const Box<Dim>& box = blocks_.box();
  bool in_place = !lists_.rebuild_forced() && blocks_.in_place(particles_, n_real_);
  if (domain_) in_place = domain_->comm().all(in_place);
  if (in_place) {
    if (domain_) domain_->refresh_halo(particles_, n_real_, HaloFields::moved);  // follow owners
    blocks_.update(particles_, eval_time_);  // ghosts follow their parents, the buffer its clock
  }
  // The lists hold while criterion (*) of cell_list.hpp does: relative motion within the skin.
  // The boundary images are another matter: a wall ghost, an outflow copy exists only for a
  // parent that was within `reach` of its boundary at the build (make_boundary_blocks), and the
  // image a parent would have now is not in the set to be measured. Such a missing image is at
  // least the parent's distance from the boundary away from any fluid particle, and that
  // distance fell by at most |d| since the build: the images are complete while every parent
  // moved by no more than the slack itself (Drift::anchored; the parents are everything before
  // the box-wall ghosts).
  const bool images = blocks_.has_images(particles_);
  typename NeighbourListLifetime<Dim>::Drift drift;
  if (in_place)
    drift = lists_.drift(particles_, blocks_.box_offset(), domain_ ? &domain_->comm() : nullptr);
  bool rebuild_now = !in_place || NeighbourListLifetime<Dim>::must_rebuild(drift, images);
  if (domain_) rebuild_now = domain_->comm().any(rebuild_now);  // halos are made together
  if (rebuild_now) {
    rebuild(report);
    drift.spread = 0.0;
    lists_.forget_drift();
  } else {
    lists_.keep(drift, images);
  }

  // The lists are complete within support (1 + skin) h0_i - 2 max|d - c| of particle i (the
  // proof of (*), with c the midrange of the displacements).
  // Individual time steps: only the particles whose step ends now are evaluated (their indices
  // are taken after the rebuild, which may have sorted the reals), each with its own time since
  // its previous evaluation; everyone when everyone's step ends.
  std::span<const std::uint32_t> only;
  std::span<const double> dt_each;
  if (timeline_.open) {
    timeline_.collect_ending(n_real_, active_, dt_each_);
    dt_each = dt_each_;
    if (active_.size() < n_real_) only = active_;
  }
  DensityOptions density_options;
  density_options.dt_since_previous = dt_since_previous;
  density_options.only = only;
  density_options.dt_each = dt_each;
  DensityReport density = compute_density(particles_, n_real_, lists_.list(),
                                          lists_.reach(n_real_, support_, drift.spread), box,
                                          scheme_, density_work_, density_options);
  auto everywhere_complete = [&] {
    return domain_ ? domain_->comm().all(density.complete()) : density.complete();
  };
  for (int retry = 0; !everywhere_complete(); ++retry) {
    if (retry == kMaxDensityRetries) {
      throw std::runtime_error(
          "density: smoothing lengths of " + std::to_string(density.out_of_reach.size())
          + " particles keep outgrowing the neighbour lists at step " + std::to_string(state_.step)
          + ", time " + std::to_string(state_.time));
    }
    // Rebuild without sorting (the indices to redo must stay valid), with the enlarged h.
    const std::vector<std::uint32_t> redo = density.out_of_reach;
    particles_.resize(n_real_);
    if (domain_) domain_->make_halo(particles_, n_real_, support_ * (1.0 + options_.skin));
    make_boundary_blocks(report);
    lists_.build(particles_, box);
    ++report.density_retries;
    drift.spread = 0.0;
    if (redo.empty()) {  // another rank's retry: the halo and lists are made anew here too
      density = DensityReport{};
      continue;
    }
    density_options.only = redo;
    density = compute_density(particles_, n_real_, lists_.list(),
                              lists_.reach(n_real_, support_, drift.spread), box, scheme_,
                              density_work_, density_options);
  }

  if (only.empty()) {
    apply_equation_of_state(particles_, IdealGas{scheme_.gamma}, 0, n_real_);
  } else {
    apply_equation_of_state(particles_, IdealGas{scheme_.gamma}, only);
  }
  update_switches(particles_, n_real_, dt_since_previous, scheme_, only, dt_each);
  if (domain_) domain_->refresh_halo(particles_, n_real_, HaloFields::evaluated);  // force pass
  blocks_.update(particles_, eval_time_);
  prepare_pair_kicks();
  compute_forces(particles_, n_real_, lists_.list(), box, scheme_, force_work_, only);
  if (!only.empty()) return;  // the time steps are the particles' own (individual_step)
  TimeStep ts = time_step(particles_, n_real_, force_work_.v_sig, scheme_);
  double limiting_id = n_real_ > 0 ? double(particles_.id[ts.particle]) : -1.0;
  if (domain_) {
    // The smallest over the ranks, the lowest rank on a tie: the same on every rank.
    const double mine[3] = {ts.dt, double(static_cast<int>(ts.limiter)), limiting_id};
    const auto all = domain_->comm().all_gather(mine);
    std::size_t best = 0;
    for (std::size_t r = 1; r < all.size(); ++r)
      if (all[r][0] < all[best][0]) best = r;
    ts.dt = all[best][0];
    ts.limiter = static_cast<TimeStepCriterion>(static_cast<int>(all[best][1]));
    limiting_id = all[best][2];
  }
  if (!(ts.dt > 0) || !std::isfinite(ts.dt)) {
    throw std::runtime_error("time step " + std::to_string(ts.dt) + " is not positive and finite ("
                             + std::string(to_string(ts.limiter)) + " criterion, particle id "
                             + std::to_string(static_cast<long long>(limiting_id)) + ") at step "
                             + std::to_string(state_.step) + ", time "
                             + std::to_string(state_.time));
  }
  state_.dt_next = std::min(ts.dt, options_.dt_max);
  report.limiter = ts.limiter;
}

template <int Dim>
StepReport Simulation<Dim>::step(double t_stop) {
  StepReport report;
  const double remaining = t_stop - state_.time;
  if (!(remaining > 0)) {
    throw std::invalid_argument("step: t_stop " + std::to_string(t_stop)
                                + " is not after the current time " + std::to_string(state_.time));
  }
  if (options_.individual_steps) return individual_step(t_stop);
  if (blocks_.spec().open()) exchange_open_boundaries(report);
  // Between steps, on the state the integrator carries (v, u at the full step), so the reset
  // persists; the evaluation of this step then takes p from the new u.
  corner_fix(report);
  double dt = std::min(state_.dt_next, options_.dt_max);
  const bool last = dt >= remaining;
  if (last) dt = remaining;
  const IntegratorView<Dim> view{
      particles_, n_real_, scheme_, ledger_, state_.boundary_work, blocks_.spec().open()};
  auto reflect = [this] { return blocks_.reflect(particles_, n_real_); };
  auto evaluate_at = [this, &report](double eval_time, double dt_since_previous) {
    eval_time_ = eval_time;
    evaluate(dt_since_previous, report);
  };
  if (options_.integrator == Integrator::leapfrog_kdk) {
    kick_drift_kick(view, scratch_, state_.time, dt, report, reflect, evaluate_at);
  } else {
    predictor_corrector(view, scratch_, state_.time, dt, state_.dt_last, report, reflect,
                        evaluate_at);
  }
  state_.time = last ? t_stop : state_.time + dt;
  state_.dt_last = dt;
  ++state_.step;
  check_everywhere();
  const bool fluxes = blocks_.spec().open() || blocks_.spec().corner_fix.options.enabled;
  if (domain_) {
    Vec<Dim> impulse = ledger_.impulse();
    domain_->comm().sum(std::span<double>(impulse.data(), Dim));
    ledger_.track(totals(), state_, fluxes, &impulse);
  } else {
    ledger_.track(totals(), state_, fluxes);
  }
  report.step = state_.step;
  report.time = state_.time;
  report.dt = dt;
  report.active = n_real_;
  return report;
}

template <int Dim>
void Simulation<Dim>::run_until(double t_end,
                                const std::function<void(const StepReport&)>& observer) {
  while (state_.time < t_end) {
    const StepReport report = step(t_end);
    if (observer) observer(report);
  }
}

template <int Dim>
ConservationErrors<Dim> Simulation<Dim>::remap(ParticleSet<Dim> particles) {
  particles.check_consistent();
  if (domain_) throw std::invalid_argument("remap: a decomposed run cannot be remapped yet");
  if (options_.individual_steps)
    throw std::invalid_argument("remap: a run on individual time steps cannot be remapped yet");
  if (particles.size() == 0) throw std::invalid_argument("remap: no particles");
  const ConservedTotals<Dim> before = totals();
  particles_ = std::move(particles);
  n_real_ = particles_.size();
  blocks_.forget_box_images();
  scratch_.clear();
  lists_.force_rebuild(true);
  const ConservationErrors<Dim> change = ledger_.book_remap(before, totals());
  check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
  StepReport report;
  evaluate(0.0, report);
  return change;
}

template <int Dim>
double Simulation<Dim>::mean_neighbours() const {
  // Gather neighbours within the support of each real particle's own h (the skin excluded).
  std::size_t count = 0;
  const Box<Dim>& box = blocks_.box();
  if (lists_.list().particles() >= n_real_) {  // not a restart before its first step
    for (std::size_t i = 0; i < n_real_; ++i) {
      const double r = support_ * particles_.h[i];
      for (std::uint32_t j : lists_.list().of(i)) {
        if (box.separation(particles_.x[i], particles_.x[j]).squaredNorm() < r * r) ++count;
      }
    }
  }
  double counts[2] = {static_cast<double>(count), static_cast<double>(n_real_)};
  if (domain_) domain_->comm().sum(counts);
  return counts[1] > 0 ? counts[0] / counts[1] : 0.0;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace shockbench::solver
