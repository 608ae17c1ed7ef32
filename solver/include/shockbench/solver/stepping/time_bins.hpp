#pragma once
// The integer timeline of individual time steps (docs/individual-time-steps.md). A particle on
// bin b takes steps of dt_max / 2^b; time is counted in ticks of dt_max / 2^kMaxBin, so every
// step begins and ends on an exact integer and a long run accumulates no rounding in its clock
// (SWIFT and Phantom count time the same way). Bins grow towards shorter steps, as Phantom's.
//
// The rules that keep a blast from running into sleeping gas (Saitoh & Makino 2009):
//   limiter  a particle that begins a step takes a bin at least max_j b_j - limit over its
//            neighbours j, i.e. a step at most 2^limit times the shortest around it;
//   wake-up  a particle in mid-step with a neighbour more than `limit` bins finer than its own
//            is cut short: its step ends now and it begins a new one on a permitted bin (SWIFT's
//            limiter, which rewinds the opening kick to the part of the step it really took).

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace shockbench::solver {

using Tick = std::int64_t;

// 2^40 ticks per dt_max: steps down to dt_max / 10^12, with room to count 2^22 of the longest.
inline constexpr int kMaxBin = 40;

// Ticks in one step of `bin` (0 <= bin <= kMaxBin).
constexpr Tick ticks_per_step(int bin) {
  return Tick{1} << (kMaxBin - bin);
}

// Whether tick t is a step boundary of `bin`: where a particle on it begins and ends its steps.
constexpr bool on_boundary(int bin, Tick t) {
  return t % ticks_per_step(bin) == 0;
}

// The coarsest bin whose boundaries include t, and no coarser than `wanted`: a step that begins
// at t must end on a boundary of its own bin, so a particle that begins at t can take no
// coarser bin than t's alignment allows.
constexpr int aligned_bin(int wanted, Tick t) {
  int bin = wanted;
  while (bin < kMaxBin && !on_boundary(bin, t)) ++bin;
  return bin;
}

// The coarsest bin whose step does not exceed dt: dt_max / 2^b <= dt. Throws
// std::invalid_argument for dt that is not positive and finite or needs a bin beyond kMaxBin.
int bin_for(double dt, double dt_max);

// The step of a bin as a time.
inline double step_of(int bin, double dt_max) {
  return dt_max / double(ticks_per_step(0) / ticks_per_step(bin));
}

// The bin a particle that begins a step at tick t takes: its own criterion's bin, at least
// finest_neighbour - limit, then aligned at t.
constexpr int limited_bin(int own, int finest_neighbour, int limit, Tick t) {
  const int floor = finest_neighbour - limit;
  return aligned_bin(own > floor ? own : floor, t);
}

// Whether a particle on bin b in mid-step must be woken by an active neighbour on bin
// b_active: the neighbour's step is more than 2^limit times shorter.
constexpr bool must_wake(int b, int b_active, int limit) {
  return b_active - b > limit;
}

}  // namespace shockbench::solver
