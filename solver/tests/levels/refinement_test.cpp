// Dynamic refinement: the indicator r = h |grad f| / f (exact for linear f on any arrangement,
// thanks to the corrected gradient) and the level rules (flag, buffer, hysteresis, coarsening,
// static regions, grading), checked cell by cell against index arithmetic.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/refinement.hpp>
#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

template <int Dim>
void check_linear_indicator(RefinementField field) {
  const LevelHierarchy levels{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<Dim>(FaceKind::open);
  auto p = test::particles_on_nodes(make_level_nodes<Dim>(make_level_grid(domain.box, levels), {}),
                                    levels, 1.0);
  test::perturb(p, domain, levels.eta, 0.4, 5);
  const Vec<Dim> g = Vec<Dim>::LinSpaced(0.3, 0.9);
  std::vector<double>& f = field == RefinementField::density ? p.rho : p.p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = 2.0;  // volumes m/rho stay positive whatever the field
    f[i] = 2.0 + g.dot(p.x[i]);
  }
  const auto neighbours = brute_force_neighbours(p, domain.box, 2.0);
  const auto r =
      refinement_indicator(p, p.size(), neighbours, domain.box, KernelType::cubic, field);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, std::abs(r[i] / (p.h[i] * g.norm() / f[i]) - 1.0));
  }
  EXPECT_TRUE(close_abs(worst, 0.0, 1e-10, "r / (h |g| / f) - 1, every particle"));
}

TEST(Refinement, IndicatorIsExactForALinearField) {
  check_linear_indicator<1>(RefinementField::density);
  check_linear_indicator<2>(RefinementField::density);
  check_linear_indicator<2>(RefinementField::pressure);
  check_linear_indicator<3>(RefinementField::density);
}

// One particle at each cell centre of a periodic 16 x 16 grid, so the indicator of a particle is
// that of its cell.
struct Grid16 {
  LevelHierarchy levels;
  LevelGrid<2> grid;
  ParticleSet<2> particles;
  std::vector<double> indicator;
};

Grid16 setup(int max_level) {
  Grid16 s;
  s.levels = {.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = max_level};
  s.grid = make_level_grid(test::uniform_domain<2>(FaceKind::periodic).box, s.levels);
  s.particles.resize(s.grid.size());
  for (std::size_t c = 0; c < s.grid.size(); ++c) s.particles.x[c] = s.grid.centre(c);
  s.indicator.assign(s.grid.size(), 0.0);
  return s;
}

// Chebyshev distance in cells on the periodic 16 x 16 grid.
long cell_distance(const LevelGrid<2>& grid, std::size_t a, std::size_t b) {
  const auto ca = grid.coords(a);
  const auto cb = grid.coords(b);
  long d = 0;
  for (int k = 0; k < 2; ++k) {
    const long diff = std::abs(static_cast<long>(ca[k]) - static_cast<long>(cb[k]));
    d = std::max(d, std::min(diff, 16 - diff));
  }
  return d;
}

TEST(Refinement, FlagBufferHysteresisAndCoarsening) {
  Grid16 s = setup(1);
  const RefinementCriterion criterion{};  // r_up 0.1, r_down 0.02, buffer 2 h_0 = 3 cells
  const std::size_t flagged = s.grid.index({3, 3});
  const std::size_t kept = s.grid.index({12, 12});      // previous level 1, r in between
  const std::size_t coarsened = s.grid.index({12, 4});  // previous level 1, r small
  s.indicator[flagged] = 0.5;
  s.indicator[kept] = 0.05;
  s.indicator[coarsened] = 0.01;
  s.grid.level[kept] = 1;
  s.grid.level[coarsened] = 1;
  LevelRegions<2> regions;
  regions.boxes.push_back({1, Vec<2>(0.75, 0.0), Vec<2>(0.875, 0.125)});  // cells 12-13, 0-1
  const auto next =
      refine_levels(s.grid, s.particles, s.indicator, criterion, s.levels, regions, 2.0);
  for (std::size_t c = 0; c < next.size(); ++c) {
    const auto xy = next.coords(c);
    const bool in_buffer = cell_distance(next, c, flagged) <= 3;
    const bool in_region = xy[0] >= 12 && xy[0] <= 13 && xy[1] <= 1;
    const int expected = in_buffer || in_region || c == kept ? 1 : 0;
    EXPECT_EQ(next.level[c], expected) << "cell " << xy[0] << ", " << xy[1];
  }
}

TEST(Refinement, FinestLevelGetsAGradedBand) {
  Grid16 s = setup(2);
  const std::size_t flagged = s.grid.index({8, 8});
  s.indicator[flagged] = 1.0;
  const auto next =
      refine_levels(s.grid, s.particles, s.indicator, RefinementCriterion{}, s.levels, {}, 2.0);
  // Level 2 within the buffer (3 cells); level 1 in a band of support * h_0 = 3 cells beyond.
  for (std::size_t c = 0; c < next.size(); ++c) {
    const long d = cell_distance(next, c, flagged);
    const int expected = d <= 3 ? 2 : (d <= 6 ? 1 : 0);
    EXPECT_EQ(next.level[c], expected) << "cell at distance " << d;
  }
}

// End to end: density steps at x = 0 and x = 2 of a periodic 4 x 0.5 box on a lattice; cells at
// the steps are refined, cells beyond reach (3 cells) plus buffer (3 cells) of them stay coarse.
TEST(Refinement, ADensityStepIsRefined) {
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 1};
  Box<2> box;
  box.hi = Vec<2>(4.0, 0.5);
  box.periodic = {true, true};
  const auto grid = make_level_grid(box, levels);
  auto p = test::particles_on_nodes(make_level_nodes<2>(grid, {}), levels, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = p.x[i][0] < 2.0 ? 1.0 : 2.0;
    p.m[i] = p.rho[i] * std::pow(levels.spacing(0), 2);
  }
  const auto neighbours = brute_force_neighbours(p, box, 2.0);
  const auto r = refinement_indicator(p, p.size(), neighbours, box, KernelType::cubic,
                                      RefinementField::density);
  const auto next = refine_levels(grid, p, r, RefinementCriterion{}, levels, {}, 2.0);
  int refined = 0;
  for (std::size_t c = 0; c < next.size(); ++c) {
    const double x = next.centre(c)[0];
    const double to_step = std::min({std::abs(x - 2.0), x, 4.0 - x});
    if (to_step < 0.1) {
      EXPECT_EQ(next.level[c], 1) << "x = " << x;
    }
    if (to_step > 7.5 / 16.0) {
      EXPECT_EQ(next.level[c], 0) << "x = " << x;
    }
    refined += next.level[c];
  }
  EXPECT_GT(refined, 0);
}

TEST(Refinement, RejectsBadCriteria) {
  EXPECT_THROW((RefinementCriterion{.r_up = 0.01, .r_down = 0.02}.validate()),
               std::invalid_argument);
  EXPECT_THROW((RefinementCriterion{.buffer = 1.0}.validate()), std::invalid_argument);
  EXPECT_THROW(parse_refinement_field("entropy"), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
