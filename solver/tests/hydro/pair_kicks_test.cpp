// The pair kicks of individual time steps (pair_kicks.hpp): the two sides of a pair get the same
// weights to the last bit, and over a pair's intervals the kicks add up to the time it spans.

#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <shockbench/solver/hydro/pair_kicks.hpp>

namespace shockbench::solver {
namespace {

PairClock clock_of(double begin, double assumed, double planned, double next, bool evaluated) {
  PairClock c;
  c.begin = begin;
  c.assumed = assumed;
  c.planned = planned;
  c.woken = std::numeric_limits<double>::infinity();
  c.end = evaluated ? 0.0 : next;
  c.next = next;
  c.revised = next;
  c.evaluated = evaluated;
  return c;
}

TEST(PairKicks, BothSidesOfAPairGetTheSameWeightsToTheLastBit) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const PairClock a = clock_of(-u(gen), u(gen), u(gen), u(gen), k % 2 == 0);
    const PairClock b = clock_of(-u(gen), u(gen), u(gen), u(gen), k % 3 == 0);
    EXPECT_EQ(pair_closing_weight(a, b), pair_closing_weight(b, a));
    EXPECT_EQ(pair_opening_weight(a, b), pair_opening_weight(b, a));
    EXPECT_EQ(pair_revision_weight(a, b), pair_revision_weight(b, a));
  }
}

// A particle on steps of 1 beside one on steps of 4, both begun at 0 and opened with the half
// step 1 assumed: the pair is kicked at 1, 2, 3 and 4, on the fine step, like a leapfrog of
// step 1 (half of 1 at the start, 1 at each kick between, half at the end of 4).
TEST(PairKicks, APairOfAFineAndACoarseParticleIsKickedOnTheFineStep) {
  double total = 0.5;  // the opening at 0
  for (int t = 1; t <= 4; ++t) {
    // Relative to now (t): the fine one began at t - 1; the coarse one at 0, planned to end at 4.
    const bool last = t == 4;
    const PairClock fine = clock_of(-1.0, 0.0, 0.0, last ? 0.0 : 1.0, true);
    const PairClock coarse =
        clock_of(-double(t), 1.0 - double(t), 4.0 - double(t), last ? 0.0 : 4.0 - t, last);
    const double close = pair_closing_weight(fine, coarse);
    const double open = pair_opening_weight(fine, coarse);
    EXPECT_DOUBLE_EQ(close, 0.5) << "t = " << t;
    EXPECT_DOUBLE_EQ(open, last ? 0.0 : 0.5) << "t = " << t;
    total += close + open;
    // The coarse one's own pairs are kicked only at 4: the half it assumed at 0 (the fine step's)
    // is corrected to the step it took.
    if (last) {
      EXPECT_DOUBLE_EQ(pair_closing_weight(coarse, far_clock()), 4.0 - 0.5);
    }
  }
  EXPECT_DOUBLE_EQ(total, 4.0);
}

// A woken particle's pairs: those kicked since the wake-up took its new end, those before it
// the planned one.
TEST(PairKicks, AWakeUpChangesTheEndOnlyForThePairsKickedSince) {
  // Began 3 ago, planned to end 5 from now; woken 1 ago to end now.
  PairClock woken = clock_of(-3.0, 5.0, 5.0, 1.0, true);
  woken.woken = -1.0;
  woken.end = 0.0;
  EXPECT_EQ(end_at(woken, -1.0), 0.0);
  EXPECT_EQ(end_at(woken, -2.0), 5.0);
  EXPECT_EQ(end_at(woken, -3.0), 5.0);  // the kick that began its step: the end it assumed
}

// A step that ends sooner than its kick assumed: the next kick takes the interval really taken
// and takes back the part of the opening half that was too long.
TEST(PairKicks, AKickAfterAShorterStepThanAssumedCorrectsTheOpeningHalf) {
  // Begun 1 ago with an assumed step of 4 (its opening half 2), evaluated now after 1.
  const PairClock a = clock_of(-1.0, 3.0, 0.0, 1.0, true);
  EXPECT_DOUBLE_EQ(pair_closing_weight(a, far_clock()), 1.0 - 2.0);
  // Its next step turns out 0.5 long instead of the assumed 1: the revision takes back a quarter.
  PairClock revised = a;
  revised.revised = 0.5;
  EXPECT_DOUBLE_EQ(pair_revision_weight(revised, far_clock()), -0.25);
  EXPECT_EQ(pair_revision_weight(clock_of(-1, 0, 0, 1, false), far_clock()), 0.0);
}

}  // namespace
}  // namespace shockbench::solver
