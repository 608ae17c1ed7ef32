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
  for (std::size_t i = 0; i < n_real_; ++i) {
    const double dt = step_of(tl.bin[i], tl.dt_max);
    tl.a_begin[i] = particles_.a[i];
    tl.dudt_begin[i] = particles_.dudt[i];
    tl.v_half[i] = particles_.v[i] + 0.5 * dt * particles_.a[i];  // opening half-kick
    tl.u_half[i] = particles_.u[i] + 0.5 * dt * particles_.dudt[i];
  }
  tl.open = true;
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
  for (std::size_t i = 0; i < n_real_; ++i) next = std::min(next, tl.end_of(i));
  const double dt = double(next - tl.tick) * tl.tick_time();
  const bool last = next == tl.end_tick;

  // Drift everyone with the half-step velocity; walls reflect it.
  for (std::size_t i = 0; i < n_real_; ++i) {
    p.v[i] = tl.v_half[i];
    p.x[i] += dt * p.v[i];
  }
  const Vec<Dim> before = total_momentum(p, n_real_);
  report.reflections = blocks_.reflect(p, n_real_);
  if (report.reflections > 0) ledger_.add_impulse(total_momentum(p, n_real_) - before);
  const Vec<Dim> force_old = total_force(p, n_real_);
  // Predicted v and u at the new tick, for the evaluation (a step that ends now: its full step).
  // A particle in mid-step is not evaluated: its density follows its velocity divergence, and
  // its pressure the predicted density and energy, for the neighbours that read them.
  asleep_.clear();
  for (std::size_t i = 0; i < n_real_; ++i) {
    tl.v_half[i] = p.v[i];
    const double own = step_of(tl.bin[i], tl.dt_max);
    const bool ends = tl.end_of(i) == next;
    const double since_middle =
        ends ? 0.5 * own : double(next - tl.begin[i]) * tl.tick_time() - 0.5 * own;
    p.v[i] = tl.v_half[i] + since_middle * tl.a_begin[i];
    p.u[i] = tl.u_half[i] + since_middle * tl.dudt_begin[i];
    if (!ends) {
      p.rho[i] *= std::exp(-p.div_v[i] * dt);
      asleep_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  apply_equation_of_state(p, IdealGas{scheme_.gamma}, asleep_);
  tl.next = next;
  advance_alpha(p, n_real_, dt, scheme_);
  eval_time_ = last ? t_stop : state_.time + dt;  // the clock of a global step, for the same bits
  evaluate(dt, report);  // may sort the reals: the timeline's columns follow
  ledger_.add_impulse(0.5 * dt * (force_old + total_force(p, n_real_)));

  // Close the steps that end now, and give them their next bin.
  std::vector<std::uint8_t>& bin = tl.bin;
  ending_.assign(n_real_, 0);
  for (std::size_t i = 0; i < n_real_; ++i) {
    if (tl.end_of(i) != next) continue;
    ending_[i] = 1;
    const double own = step_of(bin[i], tl.dt_max);
    p.v[i] = tl.v_half[i] + 0.5 * own * p.a[i];  // closing half-kick with the new rates
    p.u[i] = tl.u_half[i] + 0.5 * own * p.dudt[i];
  }
  if (!last) {
    for (std::size_t i = 0; i < n_real_; ++i) {
      if (!ending_[i]) continue;
      const double dt_own = std::min(own_step(p, i, force_work_.v_sig[i], scheme_), tl.dt_max);
      bin[i] = static_cast<std::uint8_t>(aligned_bin(bin_for(dt_own, tl.dt_max), next));
    }
    limit_bins(next, lists_.list());
    // Wake-up: a neighbour in mid-step on a bin coarser than the limit allows ends its step now.
    if (options_.wake_up) {
      for (std::size_t i = 0; i < n_real_; ++i) {
        if (ending_[i] != 1) continue;
        for (const std::uint32_t j : lists_.list().of(i)) {
          if (j >= n_real_ || ending_[j] || !must_wake(bin[j], bin[i], options_.bin_limit))
            continue;
          const double planned = step_of(bin[j], tl.dt_max);
          const double taken = double(next - tl.begin[j]) * tl.tick_time();
          const Vec<Dim> rewind = 0.5 * (planned - taken) * tl.a_begin[j];
          tl.v_half[j] -= rewind;  // the opening kick of the step it really took
          p.x[j] -= taken * rewind;
          tl.u_half[j] -= 0.5 * (planned - taken) * tl.dudt_begin[j];
          p.v[j] = tl.v_half[j] + 0.5 * taken * p.a[j];
          p.u[j] = tl.u_half[j] + 0.5 * taken * p.dudt[j];
          bin[j] = static_cast<std::uint8_t>(
              aligned_bin(std::max(int(bin[j]), int(bin[i]) - options_.bin_limit), next));
          ending_[j] = 2;
          ++report.woken;
        }
      }
    }
    for (std::size_t i = 0; i < n_real_; ++i) {
      if (!ending_[i]) continue;
      const double own = step_of(bin[i], tl.dt_max);
      tl.begin[i] = next;
      tl.a_begin[i] = p.a[i];
      tl.dudt_begin[i] = p.dudt[i];
      tl.v_half[i] = p.v[i] + 0.5 * own * p.a[i];  // opening half-kick of the next step
      tl.u_half[i] = p.u[i] + 0.5 * own * p.dudt[i];
    }
  }
  for (std::size_t i = 0; i < n_real_; ++i) report.active += ending_[i] != 0;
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
template void Simulation<1>::open_timeline(double);
template void Simulation<2>::open_timeline(double);
template void Simulation<3>::open_timeline(double);
template StepReport Simulation<1>::individual_step(double);
template StepReport Simulation<2>::individual_step(double);
template StepReport Simulation<3>::individual_step(double);

}  // namespace shockbench::solver
