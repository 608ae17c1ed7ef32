#pragma once
// The state of individual time steps between two synchronisation points (time_bins.hpp,
// docs/individual-time-steps.md): its longest step and end, the current and the next tick,
// and per real particle its bin, the tick its step began at, and the values the kicks of that
// step use (the half-step velocity and energy, and the rates at its start). At a
// synchronisation point every step has ended and nothing here is needed: a restart from a
// snapshot there begins a new timeline as the uninterrupted run does.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <shockbench/solver/core/vector.hpp>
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
  std::vector<Tick> begin;  // the tick each particle's step began at
  std::vector<Vec<Dim>> v_half, a_begin;
  std::vector<double> u_half, dudt_begin;

  double tick_time() const { return dt_max / double(ticks_per_step(0)); }
  Tick end_of(std::size_t i) const { return begin[i] + ticks_per_step(bin[i]); }
  // The particles whose step ends at `next`, and for each the time since its step began
  // (indexed like the particles; 0 for the others).
  void collect_ending(std::size_t n, std::vector<std::uint32_t>& ending,
                      std::vector<double>& since_begin) const {
    ending.clear();
    since_begin.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (end_of(i) != next) continue;
      ending.push_back(static_cast<std::uint32_t>(i));
      since_begin[i] = double(next - begin[i]) * tick_time();
    }
  }
  void resize(std::size_t n) {
    bin.resize(n);
    begin.resize(n);
    v_half.resize(n);
    a_begin.resize(n);
    u_half.resize(n);
    dudt_begin.resize(n);
  }
  // Reorders every column like the particles (entry k becomes the old entry order[k]).
  void follow(std::span<const std::size_t> order) {
    if (bin.size() != order.size()) return;
    permute_column(bin, order);
    permute_column(begin, order);
    permute_column(v_half, order);
    permute_column(a_begin, order);
    permute_column(u_half, order);
    permute_column(dudt_begin, order);
  }
};

}  // namespace shockbench::solver
