#pragma once
// The state of individual time steps between two synchronisation points (time_bins.hpp,
// docs/individual-time-steps.md): its longest step and end, the current and the next tick,
// and per real particle its bin, the ticks its step began at, was assumed and planned to end at
// and ends at (pair_kicks.hpp), the velocity and energy it drifts with, and its rates at the
// start of its step, which predict it while it is not evaluated. At a
// synchronisation point every step has ended and nothing here is needed: a restart from a
// snapshot there begins a new timeline as the uninterrupted run does.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <shockbench/solver/core/vector.hpp>
#include <shockbench/solver/hydro/pair_kicks.hpp>
#include <shockbench/solver/stepping/integrator_scratch.hpp>
#include <shockbench/solver/stepping/time_bins.hpp>

namespace shockbench::solver {

template <int Dim>
struct Timeline {
  bool open = false;    // between the first step after a sync point and the next one
  double dt_max = 0.0;  // the step of bin 0
  double t_end = 0.0;   // the synchronisation point the timeline ends at
  Tick tick = 0;        // now
  Tick next = 0;        // the tick the step under way goes to
  Tick end_tick = 0;    // the tick of t_end
  std::vector<std::uint8_t> bin;
  std::vector<Tick> begin;    // the tick each particle's step began at
  std::vector<Tick> assumed;  // the end its kicks at `begin` assumed
  std::vector<Tick> planned;  // the end its bin gave it at `begin`
  std::vector<Tick> end;      // the end it has: planned, or sooner if it was woken
  std::vector<Tick> woken;    // the tick a wake-up moved that end at, kNever if none
  std::vector<Vec<Dim>> v_half, a_begin;
  std::vector<double> u_half, dudt_begin;
  // The rates of the start of the step over the pairs kicked on other particles' steps, and the
  // tick of the last such kick: the half-kick those pairs have pending predicts it too.
  std::vector<Vec<Dim>> a_other;
  std::vector<double> dudt_other;
  std::vector<Tick> last_kick;

  static constexpr Tick kNever = std::numeric_limits<Tick>::max();

  double tick_time() const { return dt_max / double(ticks_per_step(0)); }
  // The end a particle evaluated at `next` is assumed to take for its next step: the length of
  // its step so far (its bin), or none at the end of the timeline.
  Tick assumed_next(std::size_t i) const {
    return next == end_tick ? next : next + ticks_per_step(bin[i]);
  }
  // Seconds from `next` to tick t.
  double since_next(Tick t) const { return double(t - next) * tick_time(); }
  // The pair clocks of the evaluation at `next` (pair_kicks.hpp): the n_real reals, then
  // far_clock for each of the n - n_real ghosts. Returns whether every real has the same clock
  // (one bin for everyone): every pair is then kicked on the particles' own steps.
  bool fill_clocks(std::size_t n_real, std::size_t n, std::vector<PairClock>& clocks) const {
    bool uniform = true;
    for (std::size_t i = 1; i < n_real && uniform; ++i)
      uniform = begin[i] == begin[0] && assumed[i] == assumed[0] && planned[i] == planned[0]
                && end[i] == end[0] && bin[i] == bin[0];
    clocks.assign(n, far_clock());
    for (std::size_t i = 0; i < n_real; ++i) {
      PairClock& c = clocks[i];
      c.evaluated = end[i] == next;
      c.begin = since_next(begin[i]);
      c.assumed = since_next(assumed[i]);
      c.planned = since_next(planned[i]);
      c.woken = woken[i] == kNever ? std::numeric_limits<double>::infinity() : since_next(woken[i]);
      c.end = since_next(end[i]);
      c.next = c.evaluated ? since_next(assumed_next(i)) : c.end;
      c.revised = c.next;
    }
    return uniform;
  }
  // The particles whose step ends at `next`, and for each the time since its step began
  // (indexed like the particles; 0 for the others).
  void collect_ending(std::size_t n, std::vector<std::uint32_t>& ending,
                      std::vector<double>& since_begin) const {
    ending.clear();
    since_begin.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (end[i] != next) continue;
      ending.push_back(static_cast<std::uint32_t>(i));
      since_begin[i] = double(next - begin[i]) * tick_time();
    }
  }
  void resize(std::size_t n) {
    bin.resize(n);
    begin.resize(n);
    assumed.resize(n);
    planned.resize(n);
    end.resize(n);
    woken.resize(n);
    v_half.resize(n);
    a_other.resize(n);
    dudt_other.resize(n);
    last_kick.resize(n);
    a_begin.resize(n);
    u_half.resize(n);
    dudt_begin.resize(n);
  }
  // Reorders every column like the particles (entry k becomes the old entry order[k]).
  void follow(std::span<const std::size_t> order) {
    if (bin.size() != order.size()) return;
    permute_column(bin, order);
    permute_column(begin, order);
    permute_column(assumed, order);
    permute_column(planned, order);
    permute_column(end, order);
    permute_column(woken, order);
    permute_column(v_half, order);
    permute_column(a_other, order);
    permute_column(dudt_other, order);
    permute_column(last_kick, order);
    permute_column(a_begin, order);
    permute_column(u_half, order);
    permute_column(dudt_begin, order);
  }
};

}  // namespace shockbench::solver
