// The cell list against the brute-force oracle: the same neighbour sets for random and lattice
// particles (lattices put pairs exactly at the interaction radius), in 1, 2 and 3 dimensions,
// periodic in some or all directions, with a 10x spread of h, ghosts outside an open box and a
// thin slab; the sort permutation; the Verlet-skin guarantee; box validation; thread-count
// independence of the lists.

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

template <int Dim>
Box<Dim> make_box(const Vec<Dim>& lo, const Vec<Dim>& hi, std::array<bool, Dim> periodic) {
  Box<Dim> box;
  box.lo = lo;
  box.hi = hi;
  box.periodic = periodic;
  return box;
}

// Uniform positions in [lo, hi), h uniform in [h0, spread * h0].
template <int Dim>
ParticleSet<Dim> random_particles(std::size_t n, const Vec<Dim>& lo, const Vec<Dim>& hi, double h0,
                                  double spread, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet<Dim> p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) p.x[i][k] = lo[k] + (hi[k] - lo[k]) * u(rng);
    p.h[i] = h0 * (1.0 + (spread - 1.0) * u(rng));
  }
  return p;
}

// Cell-centred lattice of `side` points per direction in [lo, lo + side*dx), equal h.
template <int Dim>
ParticleSet<Dim> lattice(int side, double dx, double lo, double h) {
  std::size_t n = 1;
  for (int k = 0; k < Dim; ++k) n *= std::size_t(side);
  ParticleSet<Dim> p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int k = 0; k < Dim; ++k) {
      p.x[i][k] = lo + (double(rest % std::size_t(side)) + 0.5) * dx;
      rest /= std::size_t(side);
    }
    p.h[i] = h;
  }
  return p;
}

// Same rows as the oracle (whose rows are in increasing j), as sets.
::testing::AssertionResult same_sets(const NeighbourList& got, const NeighbourList& want) {
  if (got.particles() != want.particles()) {
    return ::testing::AssertionFailure()
           << "rows: got " << got.particles() << ", want " << want.particles();
  }
  for (std::size_t i = 0; i < want.particles(); ++i) {
    std::vector<std::uint32_t> row(got.of(i).begin(), got.of(i).end());
    std::sort(row.begin(), row.end());
    const auto w = want.of(i);
    if (!std::equal(row.begin(), row.end(), w.begin(), w.end())) {
      return ::testing::AssertionFailure()
             << "row " << i << ": got " << row.size() << " neighbours, want " << w.size();
    }
  }
  return ::testing::AssertionSuccess() << want.pairs() << " pairs agree";
}

// Every pair of `want` is in `got`.
::testing::AssertionResult contains_all(const NeighbourList& got, const NeighbourList& want) {
  for (std::size_t i = 0; i < want.particles(); ++i) {
    std::vector<std::uint32_t> row(got.of(i).begin(), got.of(i).end());
    std::sort(row.begin(), row.end());
    for (std::uint32_t j : want.of(i)) {
      if (!std::binary_search(row.begin(), row.end(), j)) {
        return ::testing::AssertionFailure() << "pair (" << i << ", " << j << ") missing";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

template <int Dim>
::testing::AssertionResult matches_oracle(const ParticleSet<Dim>& p, const Box<Dim>& box,
                                          double support) {
  CellList<Dim> cells(support);
  cells.build(p, box);
  const NeighbourList want = brute_force_neighbours(p, box, support);
  if (want.pairs() == 0) return ::testing::AssertionFailure() << "vacuous test: no pairs";
  return same_sets(cells.neighbours(), want);
}

TEST(CellList, RandomParticlesMatchBruteForce1D) {
  const Vec<1> lo = Vec<1>::Zero(), hi = Vec<1>::Ones();
  const auto p = random_particles<1>(600, lo, hi, 0.005, 1.0, 1);
  EXPECT_TRUE(matches_oracle(p, make_box<1>(lo, hi, {false}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<1>(lo, hi, {true}), 2.0));
  const auto q = random_particles<1>(600, lo, hi, 0.003, 10.0, 2);  // h in [h0, 10 h0]
  EXPECT_TRUE(matches_oracle(q, make_box<1>(lo, hi, {true}), 2.0));
  EXPECT_TRUE(matches_oracle(q, make_box<1>(lo, hi, {false}), 3.0));
}

TEST(CellList, RandomParticlesMatchBruteForce2D) {
  const Vec<2> lo(-1.0, 0.5), hi(1.0, 2.0);
  const auto p = random_particles<2>(800, lo, hi, 0.045, 1.0, 3);
  EXPECT_TRUE(matches_oracle(p, make_box<2>(lo, hi, {false, false}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<2>(lo, hi, {true, false}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<2>(lo, hi, {false, true}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<2>(lo, hi, {true, true}), 2.0));
  const auto q = random_particles<2>(800, lo, hi, 0.012, 10.0, 4);
  EXPECT_TRUE(matches_oracle(q, make_box<2>(lo, hi, {true, true}), 2.0));
  EXPECT_TRUE(matches_oracle(q, make_box<2>(lo, hi, {true, false}), 2.0));
}

TEST(CellList, RandomParticlesMatchBruteForce3D) {
  const Vec<3> lo = Vec<3>::Zero(), hi(1.0, 1.5, 1.2);
  const auto p = random_particles<3>(1000, lo, hi, 0.09, 1.0, 5);
  EXPECT_TRUE(matches_oracle(p, make_box<3>(lo, hi, {false, false, false}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<3>(lo, hi, {true, false, true}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<3>(lo, hi, {true, true, true}), 2.0));
  const auto q = random_particles<3>(1000, lo, hi, 0.02, 10.0, 6);
  EXPECT_TRUE(matches_oracle(q, make_box<3>(lo, hi, {true, true, true}), 2.0));
  EXPECT_TRUE(matches_oracle(q, make_box<3>(lo, hi, {false, true, false}), 2.0));
}

// Lattice spacing 1/16 and h = dx: axis neighbours two sites away lie exactly on the support
// radius 2h, so these tests check that near-threshold pairs are decided as the oracle decides.
TEST(CellList, LatticeMatchesBruteForceIncludingPairsAtTheRadius) {
  const double dx = 1.0 / 16.0;
  for (double h : {dx, 1.2 * dx, 1.5 * dx}) {
    SCOPED_TRACE("h/dx = " + std::to_string(h / dx));
    EXPECT_TRUE(matches_oracle(lattice<1>(64, dx, 0.0, h),
                               make_box<1>(Vec<1>::Zero(), Vec<1>::Constant(4.0), {true}), 2.0));
    EXPECT_TRUE(matches_oracle(lattice<2>(16, dx, 0.0, h),
                               make_box<2>(Vec<2>::Zero(), Vec<2>::Ones(), {true, true}), 2.0));
    EXPECT_TRUE(matches_oracle(lattice<2>(16, dx, 0.0, h),
                               make_box<2>(Vec<2>::Zero(), Vec<2>::Ones(), {false, true}), 2.0));
    EXPECT_TRUE(matches_oracle(
        lattice<3>(10, dx, 0.0, h),
        make_box<3>(Vec<3>::Zero(), Vec<3>::Constant(0.625), {true, true, true}), 2.0));
    EXPECT_TRUE(matches_oracle(
        lattice<3>(10, dx, 0.0, h),
        make_box<3>(Vec<3>::Zero(), Vec<3>::Constant(0.625), {false, false, false}), 2.0));
  }
  // A lattice whose spacing is not a binary fraction (0.1): its sums round differently.
  EXPECT_TRUE(matches_oracle(lattice<2>(20, 0.1, 0.0, 0.1),
                             make_box<2>(Vec<2>::Zero(), Vec<2>::Constant(2.0), {true, true}),
                             2.0));
}

// Ghost particles beyond the walls of an open box: the grid covers them.
TEST(CellList, ParticlesOutsideAnOpenBoxAreFound) {
  const Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Ones();
  const auto p = random_particles<2>(700, Vec<2>(-0.06, -0.06), Vec<2>(1.06, 1.06), 0.03, 1.0, 7);
  EXPECT_TRUE(matches_oracle(p, make_box<2>(lo, hi, {false, false}), 2.0));
  const auto q =
      random_particles<3>(700, Vec<3>(-0.1, 0.0, -0.1), Vec<3>(1.1, 1.0, 1.1), 0.08, 1.0, 8);
  EXPECT_TRUE(
      matches_oracle(q, make_box<3>(Vec<3>::Zero(), Vec<3>::Ones(), {false, true, false}), 2.0));
}

// A quasi-2D slab: one or two cells across z.
TEST(CellList, ThinSlab3D) {
  const Vec<3> lo = Vec<3>::Zero(), hi(1.0, 1.0, 0.15);
  const auto p = random_particles<3>(1000, lo, hi, 0.035, 1.0, 9);
  EXPECT_TRUE(matches_oracle(p, make_box<3>(lo, hi, {true, true, true}), 2.0));
  EXPECT_TRUE(matches_oracle(p, make_box<3>(lo, hi, {true, true, false}), 2.0));
  const auto q = random_particles<3>(1000, lo, hi, 0.006, 6.0, 10);
  EXPECT_TRUE(matches_oracle(q, make_box<3>(lo, hi, {true, true, true}), 2.0));
}

// Periodic lengths just above twice the radius: the stencil sees each cell under two images.
TEST(CellList, SmallPeriodicBoxSeesEachPairOnce) {
  const Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Ones();
  const auto p = random_particles<2>(300, lo, hi, 0.245, 1.0, 11);  // 2h = 0.49 of the length
  EXPECT_TRUE(matches_oracle(p, make_box<2>(lo, hi, {true, true}), 2.0));
  const auto q = random_particles<3>(300, Vec<3>::Zero(), Vec<3>::Ones(), 0.03, 8.0, 12);
  EXPECT_TRUE(
      matches_oracle(q, make_box<3>(Vec<3>::Zero(), Vec<3>::Ones(), {true, true, true}), 2.0));
  EXPECT_TRUE(
      matches_oracle(lattice<2>(4, 0.25, 0.0, 0.2), make_box<2>(lo, hi, {true, true}), 2.0));
}

TEST(CellList, SortOrderIsAPermutationThatSortsByCell) {
  const Vec<3> lo = Vec<3>::Zero(), hi = Vec<3>::Ones();
  const Box<3> box = make_box<3>(lo, hi, {true, false, true});
  auto p = random_particles<3>(1200, lo, hi, 0.04, 3.0, 13);
  CellList<3> cells(2.0);
  cells.build(p, box);
  const std::vector<std::size_t> order(cells.sort_order().begin(), cells.sort_order().end());
  ASSERT_EQ(order.size(), p.size());
  std::vector<std::size_t> sorted(order.begin(), order.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> iota(p.size());
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_EQ(sorted, iota);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto a = cells.cell_index(p.x[order[k - 1]]), b = cells.cell_index(p.x[order[k]]);
    ASSERT_LE(a, b) << "at k = " << k;
    if (a == b) {
      ASSERT_LT(order[k - 1], order[k]) << "stable within a cell, at k = " << k;
    }
  }
  // Sorting keeps the lists valid without a rebuild, and a rebuild then finds nothing to move.
  for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = std::int64_t(i);
  cells.sort_by_cell(p);
  for (std::size_t k = 0; k < p.size(); ++k) ASSERT_EQ(p.id[k], std::int64_t(order[k]));
  const NeighbourList want = brute_force_neighbours(p, box, 2.0);
  EXPECT_TRUE(same_sets(cells.neighbours(), want));
  cells.build(p, box);
  for (std::size_t k = 0; k < p.size(); ++k) ASSERT_EQ(cells.sort_order()[k], k);
  EXPECT_TRUE(same_sets(cells.neighbours(), want));
  EXPECT_FALSE(cells.needs_rebuild(p));
}

// Sorted by cell, then a few particles moved across cells: nearly, but not exactly, cell order.
TEST(CellList, NearlySortedParticles) {
  const Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Ones();
  const Box<2> box = make_box<2>(lo, hi, {true, false});
  auto p = random_particles<2>(1200, lo, hi, 0.02, 2.0, 23);
  CellList<2> cells(2.0);
  cells.build(p, box);
  cells.sort_by_cell(p);
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < p.size(); i += 97) p.x[i] = Vec<2>(u(rng), u(rng));
  cells.build(p, box);
  bool identity = true;
  for (std::size_t k = 0; k < p.size(); ++k) identity = identity && cells.sort_order()[k] == k;
  EXPECT_FALSE(identity) << "the moves must break the cell order, or this test is vacuous";
  EXPECT_TRUE(same_sets(cells.neighbours(), brute_force_neighbours(p, box, 2.0)));
}

TEST(CellList, SkinListsKeepEveryNeighbourUntilHalfTheSkinIsUsed) {
  const double support = 2.0, skin = 0.2, h = 0.055;
  const Vec<3> lo = Vec<3>::Zero(), hi = Vec<3>::Ones();
  const Box<3> box = make_box<3>(lo, hi, {true, true, false});
  auto p = random_particles<3>(1000, lo, hi, h, 1.0, 14);
  CellList<3> cells(support, skin);
  cells.build(p, box);
  NeighbourList list;
  cells.neighbours(list);
  EXPECT_TRUE(same_sets(list, brute_force_neighbours(p, box, support * (1.0 + skin))));
  EXPECT_FALSE(cells.needs_rebuild(p));

  // Every particle moves 0.49 of half the skin distance skin * support * h, in a random direction.
  const double half_skin = 0.5 * skin * support * h;
  std::mt19937_64 rng(15);
  std::normal_distribution<double> g(0.0, 1.0);
  const ParticleSet<3> start = p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<3> dir = Vec<3>(g(rng), g(rng), g(rng)).normalized();
    p.x[i] = box.wrap(p.x[i] + 0.99 * half_skin * dir);
  }
  EXPECT_FALSE(cells.needs_rebuild(p));
  const NeighbourList now = brute_force_neighbours(p, box, support);
  EXPECT_TRUE(contains_all(list, now));
  EXPECT_FALSE(same_sets(list, now)) << "the skin must add pairs, or this test is vacuous";

  // One particle beyond half the skin: rebuild.
  p.x[7] = start.x[7] + Vec<3>(1.01 * half_skin, 0.0, 0.0);
  EXPECT_TRUE(cells.needs_rebuild(p));
  p.x[7] = start.x[7] + Vec<3>(0.99 * half_skin, 0.0, 0.0);
  EXPECT_FALSE(cells.needs_rebuild(p));
  // Growing h eats the skin: (1 + skin) h0 - h is what is left of it.
  p.h[3] = (1.0 + skin) * h * 1.001;
  EXPECT_TRUE(cells.needs_rebuild(p));
  p.h[3] = h;
  p.resize(p.size() - 1);
  EXPECT_TRUE(cells.needs_rebuild(p));
}

// Only relative motion uses up the skin (criterion (*) with c the midrange of the
// displacements): a stream carrying every particle along by three times half the skin keeps the
// lists, and they still hold every neighbour; two halves moving apart by more than the skin do not.
TEST(CellList, ACommonDriftKeepsTheListsAndRelativeMotionDoesNot) {
  const double support = 2.0, skin = 0.2, h = 0.03;
  const Vec<2> lo = Vec<2>::Zero(), hi(2.0, 1.0);
  const Box<2> box = make_box<2>(lo, hi, {false, false});
  auto p = random_particles<2>(1500, lo, hi, h, 1.0, 31);
  CellList<2> cells(support, skin);
  cells.build(p, box);
  const NeighbourList list = cells.neighbours();
  const double half_skin = 0.5 * skin * support * h;
  const ParticleSet<2> start = p;
  std::mt19937_64 rng(32);
  std::normal_distribution<double> g(0.0, 1.0);
  // A common drift of 3 half skins along x, and each particle 0.45 half skins off it.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = start.x[i] + Vec<2>(3.0 * half_skin, 0.0)
             + 0.45 * half_skin * Vec<2>(g(rng), g(rng)).normalized();
  }
  const auto drift = cells.drift(p, 10);
  EXPECT_FALSE(cells.needs_rebuild(p));
  EXPECT_LE(drift.spread, 0.9 * half_skin);
  EXPECT_GE(drift.anchored, 2.5 * half_skin) << "the plain displacement of the first 10";
  EXPECT_TRUE(contains_all(list, brute_force_neighbours(p, box, support)));
  // The left half stays and the right half moves: apart by 2.1 half skins (the skin distance
  // is 2) the lists must go, by 1.9 they hold.
  const auto split = [&](double apart) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.x[i] = start.x[i] + (start.x[i][0] > 1.0 ? Vec<2>(apart * half_skin, 0.0) : Vec<2>::Zero());
    }
  };
  split(2.1);
  EXPECT_TRUE(cells.needs_rebuild(p));
  split(1.9);
  EXPECT_FALSE(cells.needs_rebuild(p));
  EXPECT_TRUE(contains_all(list, brute_force_neighbours(p, box, support)));
}

TEST(CellList, SkinWithVariableAndGrowingH) {
  const double support = 2.0, skin = 0.25, h0 = 0.015;
  const Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Ones();
  const Box<2> box = make_box<2>(lo, hi, {true, true});
  auto p = random_particles<2>(1200, lo, hi, h0, 10.0, 16);
  CellList<2> cells(support, skin);
  cells.build(p, box);
  const NeighbourList list = cells.neighbours();
  // h grows by 10 %, so the slack is support * (0.25 - 0.10) * h0_i >= support * 0.15 * h0.
  const double budget = support * 0.15 * h0;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.h[i] *= 1.10;
    p.x[i] = box.wrap(p.x[i] + 0.49 * budget * Vec<2>(g(rng), g(rng)).normalized());
  }
  EXPECT_FALSE(cells.needs_rebuild(p));
  EXPECT_TRUE(contains_all(list, brute_force_neighbours(p, box, support)));
}

TEST(CellList, RejectsAPeriodicBoxShorterThanTwiceTheRadius) {
  const Vec<3> lo = Vec<3>::Zero(), hi(1.0, 0.3, 1.0);
  const auto p = random_particles<3>(200, lo, hi, 0.05, 1.0, 18);  // r_max <= 0.1 * 1.5
  CellList<3> cells(2.0, 0.5);  // r_max = 2 * 1.5 * max h, about 0.15: 2 r_max = 0.3 > 0.3 fails
  try {
    cells.build(p, make_box<3>(lo, Vec<3>(1.0, 0.25, 1.0), {true, true, false}));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("direction y"), std::string::npos) << what;
    EXPECT_NE(what.find("longer than 0.3"), std::string::npos) << what;
  }
  EXPECT_EQ(cells.neighbours().particles(), 0u) << "a rejected build leaves empty lists";
  EXPECT_TRUE(cells.needs_rebuild(p));
  EXPECT_NO_THROW(cells.build(p, make_box<3>(lo, hi, {true, false, false})));
  EXPECT_THROW(CellList<2>(0.0), std::invalid_argument);
  EXPECT_THROW(CellList<2>(2.0, -0.1), std::invalid_argument);
  auto bad = random_particles<2>(10, Vec<2>::Zero(), Vec<2>::Ones(), 0.1, 1.0, 19);
  bad.h[4] = 0.0;
  CellList<2> c2(2.0);
  EXPECT_THROW(c2.build(bad, Box<2>{}), std::invalid_argument);
}

TEST(CellList, EmptyAndSingleParticle) {
  ParticleSet<3> p;
  CellList<3> cells(2.0);
  cells.build(p, Box<3>{});
  NeighbourList list = cells.neighbours();
  EXPECT_EQ(list.particles(), 0u);
  p.resize(1);
  p.x[0] = Vec<3>(0.5, 0.5, 0.5);  // (resize leaves Eigen vectors uninitialised)
  p.h[0] = 0.1;
  cells.build(p, Box<3>{});
  cells.neighbours(list);
  ASSERT_EQ(list.particles(), 1u);
  EXPECT_EQ(list.pairs(), 0u);
}

// The order within each row must not depend on the number of threads (bit-for-bit restarts).
TEST(CellList, ListsAreIdenticalForOneAndTwoThreads) {
  const int threads = omp_get_max_threads();
  const Vec<3> lo = Vec<3>::Zero(), hi = Vec<3>::Ones();
  const Box<3> box = make_box<3>(lo, hi, {true, true, true});
  auto p = random_particles<3>(2500, lo, hi, 0.03, 4.0, 20);
  CellList<3> cells(2.0, 0.1);
  NeighbourList one, two;
  omp_set_num_threads(1);
  cells.build(p, box);
  cells.neighbours(one);
  omp_set_num_threads(2);
  cells.build(p, box);
  cells.neighbours(two);
  EXPECT_EQ(one.offset, two.offset);
  EXPECT_EQ(one.index, two.index);
  EXPECT_TRUE(same_sets(two, brute_force_neighbours(p, box, 2.0 * 1.1)));
  // And again sorted by cell, where thread 0 writes into the output directly; reusing `two`.
  cells.sort_by_cell(p);
  omp_set_num_threads(1);
  cells.build(p, box);
  cells.neighbours(one);
  omp_set_num_threads(2);
  cells.build(p, box);
  cells.neighbours(two);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.offset, two.offset);
  EXPECT_EQ(one.index, two.index);
  EXPECT_TRUE(same_sets(two, brute_force_neighbours(p, box, 2.0 * 1.1)));
}

// A second build into the same list, with fewer neighbours, leaves no stale entries.
TEST(CellList, RebuildIntoTheSameListObject) {
  const Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Ones();
  const Box<2> box = make_box<2>(lo, hi, {true, false});
  CellList<2> cells(2.0);
  NeighbourList list;
  for (double h : {0.06, 0.03, 0.045}) {
    const auto p = random_particles<2>(1000, lo, hi, h, 1.0, 21);
    cells.build(p, box);
    cells.neighbours(list);
    EXPECT_TRUE(same_sets(list, brute_force_neighbours(p, box, 2.0)));
  }
  // The interaction radius is support * max h.
  const auto p = random_particles<2>(100, lo, hi, 0.01, 3.0, 22);
  cells.build(p, box);
  EXPECT_TRUE(testing::close_rel(cells.interaction_radius(),
                                 2.0 * *std::max_element(p.h.begin(), p.h.end()), 1e-15,
                                 "interaction radius"));
}

}  // namespace
}  // namespace shockbench::solver
