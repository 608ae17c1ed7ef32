// Simulation::individual_step: one step of the individual time steps (time_bins.hpp,
// docs/individual-time-steps.md). Kick-drift-kick per particle on the integer timeline: every
// particle drifts on every step with its half-step velocity; a particle whose step ends is
// closed with the new rates, takes a new bin (its own criterion, the limiter, the alignment)
// and opens its next step; one in mid-step whose neighbour has become too fine is woken: its
// opening kick is rewound to the part of the step it took and it is closed now.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>
#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::solver {
namespace {

// The particle's own step: the criteria of the global step, for one particle.
template <int Dim>
double own_step(const ParticleSet<Dim>& p, std::size_t i, double v_sig, const Scheme& s) {
  const ParticleStep step = particle_step(p, i, v_sig, s);
  return std::min(step.courant, step.force);
}

}  // namespace

template <int Dim>
std::span<const double> Simulation<Dim>::signal_velocities() const {
  return {force_work_.v_sig.data(), std::min(force_work_.v_sig.size(), n_real_)};
}

template <int Dim>
void Simulation<Dim>::restore_signal_velocities(std::vector<double> v_sig) {
  if (v_sig.size() != n_real_)
    throw std::invalid_argument("restore_signal_velocities: " + std::to_string(v_sig.size())
                                + " values for " + std::to_string(n_real_) + " particles");
  force_work_.v_sig = std::move(v_sig);
}

template <int Dim>
void Simulation<Dim>::limit_bins(Tick now, const NeighbourList& list) {
  // Against the neighbours' bins, the new ones of those that begin a step now too, until the
  // limiter holds everywhere: bins only get finer, so it ends, and the result does not depend on
  // the order the particles are visited in.
  std::vector<std::uint8_t>& bin = timeline_.bin;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n_real_; ++i) {
      if (!ending_[i]) continue;
      int finest = 0;
      for (const std::uint32_t j : list.of(i))
        if (j < n_real_) finest = std::max(finest, int(bin[j]));
      const int b = limited_bin(bin[i], finest, options_.bin_limit, now);
      if (b != bin[i]) {
        bin[i] = static_cast<std::uint8_t>(b);
        changed = true;
      }
    }
  }
}

template <int Dim>
Vec<Dim> Simulation<Dim>::drift_momentum() const {
  Vec<Dim> total = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < n_real_; ++i) total += particles_.m[i] * timeline_.v_half[i];
  return total;
}

template <int Dim>
void Simulation<Dim>::open_timeline(double t_stop) {
  Timeline<Dim>& tl = timeline_;
  const double span = t_stop - state_.time;
  // The longest step divides the span into a power of two, so the span ends on a boundary of
  // every bin: the synchronisation point closes every step.
  int halvings = 0;
  tl.dt_max = span;
  while (tl.dt_max > options_.dt_max && halvings < 20) {
    tl.dt_max *= 0.5;
    ++halvings;
  }
  tl.t_end = t_stop;
  tl.tick = 0;
  tl.next = 0;
  tl.end_tick = ticks_per_step(0) << halvings;
  tl.resize(n_real_);
  std::fill(tl.begin.begin(), tl.begin.end(), Tick{0});
  for (std::size_t i = 0; i < n_real_; ++i) {
    const double dt = std::min(own_step(particles_, i, force_work_.v_sig[i], scheme_), tl.dt_max);
    tl.bin[i] = static_cast<std::uint8_t>(bin_for(dt, tl.dt_max));
  }
  // The limiter's neighbours at the start of a timeline come from an exact search over the reals
  // alone, not from the lists of the last evaluation, which a run restarted here does not have.
  ParticleSet<Dim> reals = particles_;
  reals.resize(n_real_);
  CellList<Dim> cells(support_, 0.0);
  cells.build(reals, blocks_.box());
  cells.neighbours(start_list_);
  ending_.assign(n_real_, 1);  // everyone begins now
  limit_bins(0, start_list_);
  // The opening kick is the finest step's for everyone: the two sides of every pair get the
  // same, and the pair's first kick corrects it to the pair's own interval (pair_kicks.hpp).
  int finest = 0;
  for (std::size_t i = 0; i < n_real_; ++i) finest = std::max(finest, int(tl.bin[i]));
  const double first = step_of(finest, tl.dt_max);
  for (std::size_t i = 0; i < n_real_; ++i) {
    tl.assumed[i] = ticks_per_step(finest);
    tl.planned[i] = tl.end[i] = ticks_per_step(tl.bin[i]);
    tl.woken[i] = Timeline<Dim>::kNever;
    tl.a_begin[i] = particles_.a[i];
    tl.dudt_begin[i] = particles_.dudt[i];
    tl.a_other[i] = Vec<Dim>::Zero();
    tl.dudt_other[i] = 0.0;
    tl.last_kick[i] = 0;
    tl.v_half[i] = particles_.v[i] + 0.5 * first * particles_.a[i];  // opening half-kick
    tl.u_half[i] = particles_.u[i] + 0.5 * first * particles_.dudt[i];
  }
  if (blocks_.box().bounded())
    ledger_.add_impulse(drift_momentum() - total_momentum(particles_, n_real_));
  tl.open = true;
}

template <int Dim>
void Simulation<Dim>::prepare_pair_kicks() {
  force_work_.pair_kicks = false;
  force_work_.passive.clear();
  if (!timeline_.open) return;
  force_work_.pair_kicks = !timeline_.fill_clocks(n_real_, particles_.size(), force_work_.clocks);
  if (!force_work_.pair_kicks) return;
  force_work_.marked.assign(particles_.size(), 0);
  for (std::size_t i = 0; i < n_real_; ++i) force_work_.marked[i] = force_work_.clocks[i].evaluated;
  // The reals in mid-step with a neighbour evaluated now: they take that pair's kicks.
  const NeighbourList& list = lists_.list();
  std::vector<std::uint8_t>& listed = row_flags_;
  listed.assign(n_real_, 0);
  for (const std::uint32_t i : active_) {
    for (const std::uint32_t j : list.of(i))
      if (j < n_real_ && !force_work_.marked[j]) listed[j] = 1;
  }
  for (std::size_t j = 0; j < n_real_; ++j)
    if (listed[j]) force_work_.passive.push_back(static_cast<std::uint32_t>(j));
}

template <int Dim>
void Simulation<Dim>::revise_kicks() {
  // The pairs kicked now took the next interval their evaluated member assumed; where the new bin
  // or a wake-up made it another, they are kicked again by the difference, with the same rates.
  Timeline<Dim>& tl = timeline_;
  std::vector<PairClock>& clocks = force_work_.clocks;
  std::vector<std::uint8_t>& revised = row_flags_;
  revised.assign(n_real_, 0);
  bool any = false;
  for (std::size_t i = 0; i < n_real_; ++i) {
    if (!ending_[i]) continue;
    clocks[i].revised = tl.since_next(tl.end[i]);
    if (clocks[i].revised != clocks[i].next) {
      revised[i] = 1;
      any = true;
    }
  }
  if (!any) return;
  // The rows: the revised and their neighbours (the lists are symmetric), marked 2.
  const NeighbourList& list = lists_.list();
  for (std::size_t i = 0; i < n_real_; ++i) {
    if (revised[i] != 1) continue;
    for (const std::uint32_t j : list.of(i))
      if (j < n_real_ && !revised[j]) revised[j] = 2;
  }
  revision_rows_.clear();
  force_work_.marked.assign(particles_.size(), 0);
  for (std::size_t i = 0; i < n_real_; ++i) {
    if (revised[i]) revision_rows_.push_back(static_cast<std::uint32_t>(i));
    force_work_.marked[i] = revised[i] == 1;
  }
  revise_pair_kicks(particles_, n_real_, list, blocks_.box(), scheme_, force_work_, revision_rows_);
  for (const std::uint32_t i : revision_rows_) {
    tl.v_half[i] += force_work_.open_v[i];
    tl.u_half[i] += force_work_.open_u[i];
  }
}

template <int Dim>
StepReport Simulation<Dim>::individual_step(double t_stop) {
  StepReport report;
  Timeline<Dim>& tl = timeline_;
  if (!tl.open) {
    if (force_work_.v_sig.size() < n_real_)
      throw std::logic_error(
          "individual time steps: a restart needs the signal velocities of the "
          "last evaluation (restore_signal_velocities)");
    open_timeline(t_stop);
  } else if (t_stop != tl.t_end) {
    throw std::logic_error("individual time steps: t_stop " + std::to_string(t_stop)
                           + " moved before the timeline reached its end "
                           + std::to_string(tl.t_end));
  }
  auto& p = particles_;
  Tick next = tl.end_tick;
  for (std::size_t i = 0; i < n_real_; ++i) next = std::min(next, tl.end[i]);
  const double dt = double(next - tl.tick) * tl.tick_time();
  const double tt = tl.tick_time();
  const bool last = next == tl.end_tick;

  // Drift everyone with the velocity of its kicks so far; walls reflect it.
  for (std::size_t i = 0; i < n_real_; ++i) {
    p.v[i] = tl.v_half[i];
    p.x[i] += dt * p.v[i];
  }
  const Vec<Dim> before = total_momentum(p, n_real_);
  report.reflections = blocks_.reflect(p, n_real_);
  if (report.reflections > 0) ledger_.add_impulse(total_momentum(p, n_real_) - before);
  // Predicted v and u at the new tick, for the evaluation: the drift velocity holds the opening
  // kick its step assumed, so the rates of the start of the step carry it from the middle of
  // that assumed step to now. A particle in mid-step is not evaluated: its density follows its
  // velocity divergence, and its pressure the predicted density and energy, for the neighbours
  // that read them.
  asleep_.clear();
  for (std::size_t i = 0; i < n_real_; ++i) {
    tl.v_half[i] = p.v[i];
    const double taken = double(next - tl.begin[i]) * tt;
    const double since_middle = taken - 0.5 * double(tl.assumed[i] - tl.begin[i]) * tt;
    p.v[i] = tl.v_half[i] + since_middle * tl.a_begin[i];
    p.u[i] = tl.u_half[i] + since_middle * tl.dudt_begin[i];
    if (tl.dudt_other[i] != 0.0 || tl.a_other[i] != Vec<Dim>::Zero()) {
      const double pending = 0.5 * double(next - tl.last_kick[i]) * tt;
      p.v[i] += pending * tl.a_other[i];
      p.u[i] += pending * tl.dudt_other[i];
    }
    if (tl.end[i] != next) {
      p.rho[i] *= std::exp(-p.div_v[i] * dt);
      asleep_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  apply_equation_of_state(p, IdealGas{scheme_.gamma}, asleep_);
  tl.next = next;
  advance_alpha(p, n_real_, dt, scheme_);
  eval_time_ = last ? t_stop : state_.time + dt;  // the clock of a global step, for the same bits
  evaluate(dt, report);  // may sort the reals: the timeline's columns follow
  const bool walled = blocks_.box().bounded();
  const Vec<Dim> drift_before = walled ? drift_momentum() : Vec<Dim>::Zero();

  // Close the steps that end now: their own pairs' kicks, the half assumed at their beginning
  // corrected to the step taken, and the other pairs' kicks (pair_kicks.hpp). The reals in
  // mid-step take the kicks of their pairs with those.
  const bool paired = force_work_.pair_kicks;
  std::vector<std::uint8_t>& bin = tl.bin;
  ending_.assign(n_real_, 0);
  for (std::size_t i = 0; i < n_real_; ++i) {
    if (tl.end[i] != next) continue;
    ending_[i] = 1;
    const double taken = double(next - tl.begin[i]) * tt;
    const double assumed = double(tl.assumed[i] - tl.begin[i]) * tt;
    p.v[i] = tl.v_half[i] + 0.5 * taken * p.a[i];  // closing half-kick with the new rates
    p.u[i] = tl.u_half[i] + 0.5 * taken * p.dudt[i];
    if (taken != assumed) {
      p.v[i] += 0.5 * (taken - assumed) * p.a[i];
      p.u[i] += 0.5 * (taken - assumed) * p.dudt[i];
    }
    if (paired) {
      p.v[i] += force_work_.close_v[i];
      p.u[i] += force_work_.close_u[i];
    }
  }
  if (paired) {
    for (const std::uint32_t j : force_work_.passive) {
      tl.v_half[j] += force_work_.close_v[j] + force_work_.open_v[j];
      tl.u_half[j] += force_work_.close_u[j] + force_work_.open_u[j];
      tl.last_kick[j] = next;
    }
  }
  if (!last) {
    for (std::size_t i = 0; i < n_real_; ++i) {
      if (!ending_[i]) continue;
      const double dt_own = std::min(own_step(p, i, force_work_.v_sig[i], scheme_), tl.dt_max);
      bin[i] = static_cast<std::uint8_t>(aligned_bin(bin_for(dt_own, tl.dt_max), next));
    }
    limit_bins(next, lists_.list());
    for (std::size_t i = 0; i < n_real_; ++i) {
      if (!ending_[i]) continue;
      tl.begin[i] = next;
      tl.planned[i] = tl.end[i] = next + ticks_per_step(bin[i]);
      tl.woken[i] = Timeline<Dim>::kNever;
      // The opening half-kick of the next step, with the step the pass assumed (on the old bin).
      const double opening = 0.5 * force_work_.clocks[i].next;
      tl.v_half[i] = p.v[i] + opening * p.a[i];
      tl.u_half[i] = p.u[i] + opening * p.dudt[i];
      if (paired) {
        tl.v_half[i] += force_work_.open_v[i];
        tl.u_half[i] += force_work_.open_u[i];
      }
    }
    // Wake-up: a neighbour in mid-step on a bin coarser than the limit allows ends its step at
    // the next boundary of the coarsest bin it is allowed, where its pairs' kicks are corrected
    // to the step it took (pair_kicks.hpp).
    if (options_.wake_up) {
      for (std::size_t i = 0; i < n_real_; ++i) {
        if (ending_[i] != 1) continue;
        const int allowed = int(bin[i]) - options_.bin_limit;
        for (const std::uint32_t j : lists_.list().of(i)) {
          if (j >= n_real_ || ending_[j] == 1 || !must_wake(bin[j], bin[i], options_.bin_limit))
            continue;
          const Tick step = ticks_per_step(allowed);
          const Tick end = (next / step + 1) * step;
          if (end >= tl.end[j]) continue;
          tl.end[j] = end;
          tl.woken[j] = next;
          if (ending_[j] == 0) ++report.woken;
          ending_[j] = 2;
        }
      }
    }
    if (!paired) {  // every pair on its particles' own steps, until a revision says otherwise
      force_work_.own_step_a.resize(n_real_);
      force_work_.own_step_dudt.resize(n_real_);
      for (std::size_t i = 0; i < n_real_; ++i) {
        if (ending_[i] != 1) continue;
        force_work_.own_step_a[i] = p.a[i];
        force_work_.own_step_dudt[i] = p.dudt[i];
      }
    }
    revise_kicks();
    // The rates that predict a particle in mid-step: those of the pairs kicked on its own step.
    // The pairs kicked now were opened, or revised, with the step each evaluated one takes.
    for (std::size_t i = 0; i < n_real_; ++i) {
      if (ending_[i] != 1) continue;
      tl.a_begin[i] = force_work_.own_step_a[i];
      tl.dudt_begin[i] = force_work_.own_step_dudt[i];
      tl.a_other[i] = p.a[i] - tl.a_begin[i];
      tl.dudt_other[i] = p.dudt[i] - tl.dudt_begin[i];
      tl.last_kick[i] = next;
      tl.assumed[i] = tl.end[i];
    }
  }
  for (std::size_t i = 0; i < n_real_; ++i) report.active += ending_[i] == 1;
  if (walled)
    ledger_.add_impulse((last ? total_momentum(p, n_real_) : drift_momentum()) - drift_before);
  tl.tick = next;
  if (last) tl.open = false;
  state_.time = eval_time_;
  state_.dt_last = dt;
  ++state_.step;
  check_everywhere();
  // Between sync points the inactive particles' v and u are predictions, not the integrator's
  // state: the balances are checked where every step has ended.
  if (last) ledger_.track(totals(), state_, false);
  report.step = state_.step;
  report.time = state_.time;
  report.dt = dt;
  return report;
}

template std::span<const double> Simulation<1>::signal_velocities() const;
template std::span<const double> Simulation<2>::signal_velocities() const;
template std::span<const double> Simulation<3>::signal_velocities() const;
template void Simulation<1>::restore_signal_velocities(std::vector<double>);
template void Simulation<2>::restore_signal_velocities(std::vector<double>);
template void Simulation<3>::restore_signal_velocities(std::vector<double>);
template void Simulation<1>::limit_bins(Tick, const NeighbourList&);
template void Simulation<2>::limit_bins(Tick, const NeighbourList&);
template void Simulation<3>::limit_bins(Tick, const NeighbourList&);
template Vec<1> Simulation<1>::drift_momentum() const;
template Vec<2> Simulation<2>::drift_momentum() const;
template Vec<3> Simulation<3>::drift_momentum() const;
template void Simulation<1>::revise_kicks();
template void Simulation<2>::revise_kicks();
template void Simulation<3>::revise_kicks();
template void Simulation<1>::prepare_pair_kicks();
template void Simulation<2>::prepare_pair_kicks();
template void Simulation<3>::prepare_pair_kicks();
template void Simulation<1>::open_timeline(double);
template void Simulation<2>::open_timeline(double);
template void Simulation<3>::open_timeline(double);
template StepReport Simulation<1>::individual_step(double);
template StepReport Simulation<2>::individual_step(double);
template StepReport Simulation<3>::individual_step(double);

}  // namespace shockbench::solver
