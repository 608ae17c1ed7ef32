#include <stdexcept>

#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/boundary_crossings.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

ParticleSet<2> three_particles() {
  ParticleSet<2> p;
  p.resize(3);
  p.x = {Vec<2>(-0.01, 0.5), Vec<2>(0.5, 1.25), Vec<2>(1.03, -0.2)};
  p.v = {Vec<2>(-1.0, 0.3), Vec<2>(0.2, 2.0), Vec<2>(4.0, -1.0)};
  p.id = {10, 11, 12};
  return p;
}

TEST(BoundaryCrossings, ReflectsSpecularlyAtWallsAndCounts) {
  // x: walls; y: periodic (untouched by the reflection).
  const auto spec =
      BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 1), {FaceKind::wall, FaceKind::periodic});
  auto p = three_particles();
  EXPECT_EQ(reflect_at_walls(p, 3, spec), 2u);
  EXPECT_TRUE(close_abs(p.x[0][0], 0.01, 1e-15, "reflected x at lower wall"));
  EXPECT_EQ(p.v[0][0], 1.0);
  EXPECT_EQ(p.v[0][1], 0.3);
  EXPECT_TRUE(close_abs(p.x[2][0], 0.97, 1e-15, "reflected x at upper wall"));
  EXPECT_EQ(p.v[2][0], -4.0);
  EXPECT_EQ(p.x[1][1], 1.25);  // periodic axis left to wrap_periodic
}

TEST(BoundaryCrossings, OpenFacesAndGhostRangeAreLeftAlone) {
  auto spec = BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 1), {FaceKind::wall, FaceKind::open});
  spec.faces[0][1] = FaceKind::open;
  auto p = three_particles();
  EXPECT_EQ(reflect_at_walls(p, 2, spec), 1u);  // particle 2 is beyond n_real and an open face
  EXPECT_EQ(p.x[2][0], 1.03);
}

TEST(BoundaryCrossings, ThrowsNamingAParticleThatJumpedTheBox) {
  const auto spec =
      BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 1), {FaceKind::wall, FaceKind::wall});
  auto p = three_particles();
  p.x[1][0] = 2.5;
  try {
    reflect_at_walls(p, 3, spec);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("id 11"), std::string::npos) << e.what();
  }
}

TEST(BoundaryCrossings, WrapsPeriodicAxesOnly) {
  Box<2> box;
  box.lo = Vec<2>(0, 0);
  box.hi = Vec<2>(1, 1);
  box.periodic = {false, true};
  auto p = three_particles();
  EXPECT_EQ(wrap_periodic(p, 3, box), 2u);
  EXPECT_TRUE(close_abs(p.x[1][1], 0.25, 1e-15, "wrapped y"));
  EXPECT_TRUE(close_abs(p.x[2][1], 0.8, 1e-15, "wrapped y"));
  EXPECT_EQ(p.x[0][0], -0.01);  // x is not periodic
}

}  // namespace
}  // namespace shockbench::solver
