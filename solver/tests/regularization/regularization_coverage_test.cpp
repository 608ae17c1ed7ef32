// "Every level boundary and every body stays free of holes and overlaps after a regularization
// (a test counts particles per lattice cell)". Two levels in a walled box, a body crossing the
// level boundary (a disc in 2D, a ball in 3D), a static polygon region in 2D. The old set is a
// perturbed single-level lattice; after the scatter every sub-cell of the new level structure
// must hold exactly one particle, at its centre, unless its centre is inside the body (then
// none), and no particle may lie inside the body. The expected level of each coarse cell is
// computed here from the region geometry directly.

#include <cmath>
#include <functional>
#include <map>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/regularization/regularize.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

template <int Dim>
void check_coverage(const LevelRegions<Dim>& regions,
                    const std::function<int(const Vec<Dim>&)>& expected_level,
                    const BodyPredicate<Dim>& body, int cells) {
  const LevelHierarchy levels{.h0 = 1.5 / cells, .eta = 1.5, .max_level = 1};
  const auto domain = test::uniform_domain<Dim>(FaceKind::wall);
  auto grid = make_level_grid(domain.box, levels);
  apply_level_regions(grid, regions, levels);

  // Old gas: fine lattice outside the body, perturbed (a different lattice from the new one).
  auto old_grid = make_level_grid(domain.box, levels);
  std::fill(old_grid.level.begin(), old_grid.level.end(), 1);
  auto old = test::particles_on_nodes(make_level_nodes<Dim>(old_grid, body), levels, 1.0);
  test::perturb(old, domain, levels.eta, 0.3, 7);

  const auto result =
      regularize(old, old.size(), make_level_nodes<Dim>(grid, body), levels, domain, {}, 0);
  const auto& p = result.particles;
  EXPECT_EQ(result.report.empty_nodes, 0u);

  // Count particles per (level, fine-cell index) and check each sits at its cell centre.
  const double d0 = 1.0 / cells;
  std::map<std::pair<int, std::array<long, Dim>>, int> count;
  double worst_offset = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_FALSE(body && body(p.x[i])) << "particle " << i << " inside the body";
    const int k = p.level[i];
    const double dk = d0 / (1 << k);
    std::array<long, Dim> cell{};
    for (int a = 0; a < Dim; ++a) {
      cell[a] = static_cast<long>(std::floor(p.x[i][a] / dk));
      worst_offset = std::max(worst_offset, std::abs(p.x[i][a] - (cell[a] + 0.5) * dk) / dk);
    }
    ++count[{k, cell}];
    EXPECT_EQ(p.h[i], levels.h(k));
  }
  EXPECT_TRUE(close_abs(worst_offset, 0.0, 1e-12, "distance from the cell centre / spacing"));

  // Walk every coarse cell and every sub-cell of its expected level.
  std::size_t expected_total = 0;
  int holes = 0;
  int overlaps = 0;
  int misplaced = 0;
  std::array<long, Dim> c{};
  for (long n = 0; n < static_cast<long>(std::pow(cells, Dim)); ++n) {
    long rest = n;
    Vec<Dim> centre;
    for (int a = 0; a < Dim; ++a) {
      c[a] = rest % cells;
      rest /= cells;
      centre[a] = (c[a] + 0.5) * d0;
    }
    const int k = expected_level(centre);
    const long per_axis = 1L << k;
    for (long s = 0; s < std::pow(per_axis, Dim); ++s) {
      long r = s;
      std::array<long, Dim> fine{};
      Vec<Dim> y;
      for (int a = 0; a < Dim; ++a) {
        fine[a] = c[a] * per_axis + r % per_axis;
        r /= per_axis;
        y[a] = (fine[a] + 0.5) * d0 / per_axis;
      }
      const bool solid = body && body(y);
      const auto it = count.find({k, fine});
      const int found = it == count.end() ? 0 : it->second;
      if (it != count.end()) count.erase(it);
      if (solid) {
        overlaps += found;
      } else {
        ++expected_total;
        holes += found == 0;
        overlaps += found > 1 ? found - 1 : 0;
      }
    }
  }
  for (const auto& [key, n] : count) misplaced += n;  // particles in cells of the wrong level
  EXPECT_EQ(holes, 0);
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(misplaced, 0);
  EXPECT_EQ(p.size(), expected_total);
  EXPECT_TRUE(close_abs(result.report.drift.mass, 0.0, 1e-12, "mass drift"));
}

TEST(RegularizationCoverage, TwoLevelsAndADiscIn2D) {
  LevelRegions<2> regions;
  regions.boxes.push_back({1, Vec<2>(0.25, 0.25), Vec<2>(0.75, 0.75)});
  // A triangle, partly outside the box region.
  regions.polygons.push_back({1, {Vec<2>(0.6, 0.05), Vec<2>(0.95, 0.05), Vec<2>(0.95, 0.5)}});
  const auto expected = [](const Vec<2>& x) {
    const bool in_box = x[0] >= 0.25 && x[0] < 0.75 && x[1] >= 0.25 && x[1] < 0.75;
    // Below the hypotenuse y = 0.05 + (x - 0.6) * 0.45 / 0.35, right of nothing else.
    const bool in_triangle = x[1] > 0.05 && x[0] < 0.95 && x[1] < 0.05 + (x[0] - 0.6) * 0.45 / 0.35;
    return in_box || in_triangle ? 1 : 0;
  };
  // The disc straddles the region boundary y = 0.25.
  const BodyPredicate<2> disc = [](const Vec<2>& x) {
    return (x - Vec<2>(0.45, 0.27)).norm() < 0.13;
  };
  check_coverage<2>(regions, expected, disc, 20);
}

TEST(RegularizationCoverage, TwoLevelsAndABallIn3D) {
  LevelRegions<3> regions;
  regions.boxes.push_back({1, Vec<3>(0.0, 0.0, 0.5), Vec<3>(1.0, 0.5, 1.0)});
  const auto expected = [](const Vec<3>& x) { return x[1] < 0.5 && x[2] >= 0.5 ? 1 : 0; };
  const BodyPredicate<3> ball = [](const Vec<3>& x) {
    return (x - Vec<3>(0.5, 0.5, 0.5)).norm() < 0.22;
  };
  check_coverage<3>(regions, expected, ball, 8);
}

TEST(RegularizationCoverage, TwoLevelsIn1D) {
  LevelRegions<1> regions;
  regions.boxes.push_back({1, Vec<1>(0.3), Vec<1>(0.6)});
  const auto expected = [](const Vec<1>& x) { return x[0] >= 0.3 && x[0] < 0.6 ? 1 : 0; };
  check_coverage<1>(regions, expected, {}, 20);
}

}  // namespace
}  // namespace shockbench::solver
