// "The scatter transfer conserves mass, momentum and total energy to 1e-12 relative"
// (docs/method.md sec. 3.3): random perturbed particle sets with random masses, velocities and
// energies, in 1D, 2D and 3D, periodic, walled and mixed, onto one level and onto two.

#include <cmath>
#include <cstdio>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/regularization/regularize.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

struct Case {
  const char* name;
  FaceKind faces;
  bool two_levels;  // new lattice: a level-1 block in one corner region
};

// Old set: the level-0 lattice (or a level-1 lattice where `old_fine`), perturbed by 0.4 spacings;
// new set: a level structure of its own, so old and new lattices differ.
template <int Dim>
void check_conservation(const Case& c, std::uint32_t seed) {
  SCOPED_TRACE(c.name);
  const LevelHierarchy levels{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 1};  // Delta_0 = 1/8
  const auto domain = test::uniform_domain<Dim>(c.faces);

  LevelGrid<Dim> old_grid = make_level_grid(domain.box, levels);
  LevelRegions<Dim> old_regions;
  old_regions.boxes.push_back({1, Vec<Dim>::Constant(0.5), Vec<Dim>::Constant(1.0)});
  apply_level_regions(old_grid, old_regions, levels);
  auto old = test::particles_on_nodes(make_level_nodes<Dim>(old_grid, {}), levels, 1.0);
  test::perturb(old, domain, levels.eta, 0.4, seed, Vec<Dim>(Vec<Dim>::Constant(3.0)));

  LevelGrid<Dim> grid = make_level_grid(domain.box, levels);
  if (c.two_levels) {
    LevelRegions<Dim> regions;
    regions.boxes.push_back({1, Vec<Dim>::Constant(0.25), Vec<Dim>::Constant(0.75)});
    apply_level_regions(grid, regions, levels);
  }
  const auto nodes = make_level_nodes<Dim>(grid, {});

  const auto result = regularize(old, old.size(), nodes, levels, domain, {}, 1000);
  const auto& r = result.report;
  const auto before = conserved_totals(old, old.size());
  const auto after = conserved_totals(result.particles, result.particles.size());

  EXPECT_TRUE(close_rel(after.mass, before.mass, 1e-12, "mass"));
  // Momentum relative to sum m|v|: a scale that is not small when the total happens to be.
  double momentum_scale = 0.0;
  for (std::size_t j = 0; j < old.size(); ++j) momentum_scale += old.m[j] * old.v[j].norm();
  for (int a = 0; a < Dim; ++a) {
    EXPECT_TRUE(close_abs((after.momentum[a] - before.momentum[a]) / momentum_scale, 0.0, 1e-12,
                          "momentum component / sum m|v|"));
  }
  EXPECT_TRUE(close_rel(after.total(), before.total(), 1e-12, "total energy"));
  // Heat is generated, never destroyed: the kinetic energy of the spread goes into u.
  EXPECT_GT(after.thermal, before.thermal);
  EXPECT_EQ(r.nearest_node_fallbacks, 0u);
  EXPECT_EQ(r.empty_nodes, 0u);
  EXPECT_EQ(r.new_particles, nodes.size());
  EXPECT_EQ(r.first_id, 1000);
  EXPECT_EQ(r.next_id, 1000 + static_cast<std::int64_t>(nodes.size()));
  // The report's drift is the same measurement.
  EXPECT_TRUE(close_abs(r.drift.mass, 0.0, 1e-12, "report drift.mass"));
  EXPECT_TRUE(close_abs(r.drift.energy, 0.0, 1e-12, "report drift.energy"));
  for (std::size_t k = 0; k < result.particles.size(); ++k) {
    ASSERT_GE(result.particles.u[k], 0.0);
    ASSERT_GT(result.particles.m[k], 0.0);
  }
  std::printf("[scatter %dD %s] drift: mass %.2e energy %.2e momentum/P %.2e\n", Dim, c.name,
              r.drift.mass, r.drift.energy, r.drift.momentum.norm());
}

const Case cases[] = {{"periodic, one level", FaceKind::periodic, false},
                      {"periodic, two levels", FaceKind::periodic, true},
                      {"walls, one level", FaceKind::wall, false},
                      {"walls, two levels", FaceKind::wall, true},
                      {"open, two levels", FaceKind::open, true}};

TEST(ScatterConservation, OneDimension) {
  for (const auto& c : cases) check_conservation<1>(c, 11);
}
TEST(ScatterConservation, TwoDimensions) {
  for (const auto& c : cases) check_conservation<2>(c, 12);
}
TEST(ScatterConservation, ThreeDimensions) {
  for (const auto& c : cases) check_conservation<3>(c, 13);
}

// Old particles whose support holds no node (inside a body, where no node is made) give their
// whole content to the nearest node: still conservative, and counted.
TEST(ScatterConservation, StrandedParticlesGoToTheNearestNode) {
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<2>(FaceKind::wall);
  const Vec<2> centre(0.5, 0.5);
  const double radius = 0.3;
  const BodyPredicate<2> body = [&](const Vec<2>& x) { return (x - centre).norm() < radius; };
  const auto grid = make_level_grid(domain.box, levels);
  auto old = test::particles_on_nodes(make_level_nodes<2>(grid, {}), levels, 1.0);
  test::perturb(old, domain, levels.eta, 0.3, 21);
  // Stranded: deeper in the body than the reach 2 h_0 (plus half a spacing).
  std::size_t stranded = 0;
  for (std::size_t j = 0; j < old.size(); ++j) {
    if ((old.x[j] - centre).norm() < radius - 2.0 * levels.h0 - 0.5 * levels.spacing(0)) {
      ++stranded;
    }
  }
  ASSERT_GT(stranded, 0u);
  const auto nodes = make_level_nodes<2>(grid, body);
  const auto result = regularize(old, old.size(), nodes, levels, domain, {}, 0);
  EXPECT_GE(result.report.nearest_node_fallbacks, stranded);
  EXPECT_TRUE(close_abs(result.report.drift.mass, 0.0, 1e-12, "mass drift"));
  EXPECT_TRUE(close_abs(result.report.drift.momentum.norm(), 0.0, 1e-12, "momentum drift"));
  EXPECT_TRUE(close_abs(result.report.drift.energy, 0.0, 1e-12, "energy drift"));
}

// Nodes nobody reaches get no mass and are dropped (a vacuum stays empty), without loss.
TEST(ScatterConservation, UnreachedNodesAreDropped) {
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<2>(FaceKind::wall);
  const auto grid = make_level_grid(domain.box, levels);
  const auto all = make_level_nodes<2>(grid, {});
  // Old gas only in x < 0.5 (on the lattice there): nodes with x > 0.5 + 2 h_0 are out of reach.
  ParticleSet<2> old;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all.x[i][0] < 0.5) {
      old.resize(old.size() + 1);
      const std::size_t j = old.size() - 1;
      old.x[j] = all.x[i];
      old.m[j] = all.volume[i];
      old.h[j] = levels.h0;
      old.u[j] = 1.0;
      old.v[j] = Vec<2>(0.3, -0.2);
    }
  }
  std::size_t unreachable = 0;
  for (std::size_t i = 0; i < all.size(); ++i) unreachable += all.x[i][0] > 0.5 + 2 * levels.h0;
  const auto result = regularize(old, old.size(), all, levels, domain, {}, 0);
  EXPECT_GE(result.report.empty_nodes, unreachable);
  EXPECT_EQ(result.report.new_particles + result.report.empty_nodes, all.size());
  EXPECT_TRUE(close_abs(result.report.drift.mass, 0.0, 1e-12, "mass drift"));
  EXPECT_TRUE(close_abs(result.report.drift.energy, 0.0, 1e-12, "energy drift"));
}

}  // namespace
}  // namespace shockbench::solver
