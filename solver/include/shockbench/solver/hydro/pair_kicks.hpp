#pragma once
// The pair kicks of individual time steps (docs/individual-time-steps.md, "Pair kicks"): every
// pair of particles is kicked whenever one of the two is evaluated, both sides with the same
// interval, so that momentum is exact bookkeeping whatever the two particles' steps are.
//
// A kick-drift-kick pair gets half of the interval before the kick (since the pair was last
// kicked) and half of the interval after it (until one of the two is evaluated again). The
// second is not known when the forces are summed, because the particle evaluated now takes its
// next step from those forces: it is assumed to keep its step, and the next kick of the pair
// corrects the half that was assumed by the half that was taken, with the forces of then. Where
// the new bins differ from the assumed ones, the pairs kicked now are revised at once with the
// forces of now (pair_revision_weight): only a woken particle's pairs wait for their next kick.

#include <algorithm>
#include <limits>

namespace shockbench::solver {

// One particle's clock, in time relative to the evaluation under way.
struct PairClock {
  double begin = 0.0;      // its step began (<= 0): its last kick
  double assumed = 0.0;    // the end of that step the kicks at its beginning assumed
  double planned = 0.0;    // the end of that step it took once its next bin was known
  double woken = 0.0;      // when a wake-up moved that end to `end` (+inf: never)
  double end = 0.0;        // the end it has now (0: it is evaluated now)
  double next = 0.0;       // evaluated now: the end of its next step as assumed now; else its end
  double revised = 0.0;    // `next` as it turned out once the new bins were known
  bool evaluated = false;  // its step ends now
};

// A clock that never constrains a pair: a wall ghost's, so that a real particle's pairs with
// ghosts are kicked on its own step (the weight of the particle alone).
inline constexpr PairClock far_clock() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return PairClock{-inf, inf, inf, inf, inf, inf, inf, false};
}

// The weights the pair (a, b) is kicked with now, both symmetric in a and b to the last bit:
// the closing, the whole interval since its last kick less the half of it the kick then
// assumed (the closing half-kick and the correction of the opening one), and the opening, half
// of the next interval as assumed now.
// The end of a's step that a pair's kick at `last` took: the assumed one if the kick began it,
// else the planned one, or the one a wake-up gave it for kicks since.
inline double end_at(const PairClock& a, double last) {
  if (a.begin == last) return a.assumed;
  return last >= a.woken ? a.end : a.planned;
}

inline double pair_closing_weight(const PairClock& a, const PairClock& b) {
  const double last = std::max(a.begin, b.begin);
  const double end_a = end_at(a, last);
  const double end_b = end_at(b, last);
  const double assumed_then = std::min(end_a, end_b) - last;
  return -last - 0.5 * assumed_then;
}
inline double pair_opening_weight(const PairClock& a, const PairClock& b) {
  return 0.5 * std::min(a.next, b.next);
}

// The kick that revises the one a pair got now with the assumed next interval to the one with
// the interval it has (only pairs with a member evaluated now were kicked now).
inline double pair_revision_weight(const PairClock& a, const PairClock& b) {
  if (!(a.evaluated || b.evaluated)) return 0.0;
  return 0.5 * (std::min(a.revised, b.revised) - std::min(a.next, b.next));
}

}  // namespace shockbench::solver
