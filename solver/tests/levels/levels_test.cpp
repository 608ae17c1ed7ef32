// Stepwise levels: the hierarchy, the block grid, static regions, dilation, grading and the
// level lattices (nesting, volumes, alignment).

#include <cmath>
#include <stdexcept>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_grading.hpp>
#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/levels/levels.hpp>
#include <shockbench/solver/regularization/level_nodes.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

TEST(Levels, HierarchyHalvesHAndSpacing) {
  const LevelHierarchy levels{.h0 = 0.3, .eta = 1.5, .max_level = 3};
  EXPECT_EQ(levels.h(0), 0.3);
  EXPECT_EQ(levels.h(3), 0.3 / 8);
  EXPECT_TRUE(close_rel(levels.spacing(2), 0.3 / 4 / 1.5, 1e-15, "Delta_2 = h_2 / eta"));
  EXPECT_THROW((LevelHierarchy{.h0 = 0.0}.validate()), std::invalid_argument);
  EXPECT_THROW((LevelHierarchy{.h0 = 1.0, .eta = -1.0}.validate()), std::invalid_argument);
  EXPECT_THROW((LevelHierarchy{.h0 = 1.0, .eta = 1.5, .max_level = 11}.validate()),
               std::invalid_argument);
}

TEST(Levels, GridCellsAreCoarseLatticeCells) {
  Box<2> box;
  box.hi = Vec<2>(2.0, 0.5);
  const LevelHierarchy levels{.h0 = 1.5 * 0.1, .eta = 1.5, .max_level = 1};  // Delta_0 = 0.1
  const auto grid = make_level_grid(box, levels);
  EXPECT_EQ(grid.cells[0], 20u);
  EXPECT_EQ(grid.cells[1], 5u);
  EXPECT_EQ(grid.size(), 100u);
  EXPECT_TRUE(close_rel(grid.cell_size[0], 0.1, 1e-15, "cell size"));
  for (std::size_t c = 0; c < grid.size(); ++c) {
    ASSERT_EQ(grid.cell_of(grid.centre(c)), c);
    ASSERT_EQ(grid.index(grid.coords(c)), c);
  }
  EXPECT_FALSE(grid.cell_of(Vec<2>(-0.01, 0.2)).has_value());
  EXPECT_FALSE(grid.cell_of(Vec<2>(1.0, 0.5)).has_value());  // hi is outside (half-open)
}

TEST(Levels, RegionsTakeTheHighestLevel) {
  LevelRegions<2> regions;
  regions.boxes.push_back({1, Vec<2>(0.0, 0.0), Vec<2>(0.5, 0.5)});
  regions.boxes.push_back({2, Vec<2>(0.25, 0.25), Vec<2>(0.75, 0.75)});
  regions.polygons.push_back({3, {Vec<2>(0.8, 0.8), Vec<2>(1.0, 0.8), Vec<2>(0.9, 1.0)}});
  EXPECT_EQ(level_at(regions, Vec<2>(0.1, 0.1)), 1);
  EXPECT_EQ(level_at(regions, Vec<2>(0.3, 0.3)), 2);  // in both boxes
  EXPECT_EQ(level_at(regions, Vec<2>(0.9, 0.85)), 3);
  EXPECT_EQ(level_at(regions, Vec<2>(0.81, 0.99)), 0);  // outside the triangle
  EXPECT_EQ(level_at(regions, Vec<2>(0.5, 0.1)), 0);    // hi face excluded
  EXPECT_NO_THROW(regions.validate(3));
  EXPECT_THROW(regions.validate(2), std::invalid_argument);
  LevelRegions<3> polygons_in_3d;
  polygons_in_3d.polygons.push_back({1, {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 1)}});
  EXPECT_THROW(polygons_in_3d.validate(1), std::invalid_argument);
}

TEST(Levels, DilationIsACubeAndWrapsPeriodicAxes) {
  Box<2> box;
  box.hi = Vec<2>(1.0, 1.0);
  box.periodic = {true, false};
  const LevelHierarchy levels{.h0 = 0.1, .eta = 1.0, .max_level = 1};  // 10 x 10 cells
  const auto grid = make_level_grid(box, levels);
  std::vector<bool> mask(grid.size());
  mask[grid.index({0, 0})] = true;
  const auto band = dilate_cells(grid, mask, 2);
  std::size_t count = 0;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const auto xy = grid.coords(c);
    const long dx = std::min<long>(xy[0], 10 - static_cast<long>(xy[0]));  // periodic in x
    const bool expected = dx <= 2 && xy[1] <= 2;                           // walled in y
    EXPECT_EQ(band[c], expected) << "cell " << xy[0] << ", " << xy[1];
    count += band[c];
  }
  EXPECT_EQ(count, 15u);  // 5 in x (wrapped) times 3 in y (cut at the face)
  EXPECT_EQ(cells_for_distance(grid, 0.3), 3u);
  EXPECT_EQ(cells_for_distance(grid, 0.31), 4u);
}

// After grading no cell of level k >= 2 lies within support * h_{k-2} of a cell of level <= k-2
// (distance between the cell boxes, brute force over pairs).
TEST(Levels, GradingKeepsJumpsToOneLevel) {
  Box<2> box;
  box.hi = Vec<2>(2.0, 2.0);
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 3};
  auto grid = make_level_grid(box, levels);
  grid.level[grid.index({16, 16})] = 3;
  grid.level[grid.index({2, 30})] = 2;
  grade_levels(grid, levels, 2.0);
  const double support = 2.0;
  int violations = 0;
  for (std::size_t a = 0; a < grid.size(); ++a) {
    for (std::size_t b = 0; b < grid.size(); ++b) {
      const int ka = grid.level[a];
      const int kb = grid.level[b];
      if (ka < 2 || kb > ka - 2) continue;
      // Gap between the two cell boxes.
      const Vec<2> gap =
          ((grid.centre(a) - grid.centre(b)).cwiseAbs() - grid.cell_size).cwiseMax(Vec<2>::Zero());
      if (gap.norm() < support * levels.h(ka - 2)) ++violations;
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(grid.level[grid.index({16, 16})], 3);
  EXPECT_EQ(grid.level[grid.index({17, 16})], 2);
  EXPECT_GE(grid.level[grid.index({4, 30})], 1);
  EXPECT_EQ(grid.level[grid.index({31, 0})], 0);  // far away: untouched
}

// Each level-k coarse cell holds 2^(k d) nodes at its sub-cell centres; volumes add up to the
// box; each node of a level is the centroid of the 2^d nodes of the next level that would fill
// its cell (the lattices are aligned and nested).
template <int Dim>
void check_nodes() {
  const LevelHierarchy levels{.h0 = 1.5 / 6.0, .eta = 1.5, .max_level = 2};
  const auto domain = test::uniform_domain<Dim>(FaceKind::wall);
  auto coarse = make_level_grid(domain.box, levels);
  auto grid = coarse;
  for (std::size_t c = 0; c < grid.size(); ++c) grid.level[c] = static_cast<std::uint8_t>(c % 3);
  const auto nodes = make_level_nodes<Dim>(grid, {});
  std::size_t expected = 0;
  for (const auto k : grid.level) expected += std::size_t{1} << (k * Dim);
  ASSERT_EQ(nodes.size(), expected);
  double volume = 0.0;
  for (const double v : nodes.volume) volume += v;
  EXPECT_TRUE(close_rel(volume, 1.0, 1e-12, "sum of node volumes = box volume"));

  for (int k = 0; k < 2; ++k) {
    std::fill(coarse.level.begin(), coarse.level.end(), static_cast<std::uint8_t>(k));
    auto finer = coarse;
    std::fill(finer.level.begin(), finer.level.end(), static_cast<std::uint8_t>(k + 1));
    const auto a = make_level_nodes<Dim>(coarse, {});
    const auto b = make_level_nodes<Dim>(finer, {});
    // Level k+1 node n of coarse cell c is b[c 2^((k+1)d) + n]; level k node m is a[c 2^(kd) + m].
    const std::size_t na = std::size_t{1} << (k * Dim);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      // The 2^d level-(k+1) nodes nearest to a[i] are at distance Delta_{k+1} sqrt(d) / 2.
      Vec<Dim> centroid = Vec<Dim>::Zero();
      int found = 0;
      const std::size_t cell = i / na;
      const std::size_t nb = std::size_t{1} << ((k + 1) * Dim);
      for (std::size_t s = cell * nb; s < (cell + 1) * nb; ++s) {
        if ((b.x[s] - a.x[i]).cwiseAbs().maxCoeff() < 0.5 * levels.spacing(k)) {
          centroid += b.x[s];
          ++found;
        }
      }
      ASSERT_EQ(found, 1 << Dim);
      worst = std::max(worst, (centroid / found - a.x[i]).norm());
    }
    EXPECT_TRUE(close_abs(worst, 0.0, 1e-14, "level-k node - centroid of its level-k+1 nodes"));
  }
  // Walls halfway between rows on every level: the first row is Delta_k / 2 from the face.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double dk = 1.0 / 6.0 / (1 << nodes.level[i]);
    for (int a = 0; a < Dim; ++a) {
      const double rows = nodes.x[i][a] / dk - 0.5;
      ASSERT_NEAR(rows, std::round(rows), 1e-9);
    }
  }
}

TEST(Levels, NodesFillEachCellWithItsLevelLattice) {
  check_nodes<1>();
  check_nodes<2>();
  check_nodes<3>();
}

TEST(Levels, NodesInsideABodyAreNotMade) {
  const LevelHierarchy levels{.h0 = 1.5 / 10.0, .eta = 1.5, .max_level = 0};
  const auto grid = make_level_grid(test::uniform_domain<2>(FaceKind::wall).box, levels);
  const BodyPredicate<2> step = [](const Vec<2>& x) { return x[0] > 0.6 && x[1] < 0.2; };
  const auto nodes = make_level_nodes<2>(grid, step);
  EXPECT_EQ(nodes.size(), 100u - 4u * 2u);
  for (const auto& x : nodes.x) EXPECT_FALSE(step(x));
}

}  // namespace
}  // namespace shockbench::solver
