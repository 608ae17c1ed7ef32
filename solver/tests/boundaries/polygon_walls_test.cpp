#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <stdexcept>
#include <vector>

#include "support/wall_bodies.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/outflow.hpp>
#include <shockbench/solver/boundaries/polygon_walls.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

// Deterministic scattered points in [lo, hi] (a Kronecker sequence).
std::vector<Vec<2>> scattered(std::size_t n, const Vec<2>& lo, const Vec<2>& hi) {
  std::vector<Vec<2>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double f0 = std::fmod(0.5 + 0.7548776662466927 * double(i + 1), 1.0);
    const double f1 = std::fmod(0.5 + 0.5698402909980532 * double(i + 1), 1.0);
    x[i] = Vec<2>(lo[0] + f0 * (hi[0] - lo[0]), lo[1] + f1 * (hi[1] - lo[1]));
  }
  return x;
}

// Particles at the points outside every body, with distinct fields.
ParticleSet<2> fluid_at(const std::vector<Vec<2>>& points, std::span<const Body> bodies) {
  ParticleSet<2> p;
  for (const auto& x : points) {
    bool fluid = true;
    for (const Body& b : bodies) fluid = fluid && !inside(b, x);
    if (!fluid) continue;
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.v[i] = Vec<2>(1.0 + 0.01 * double(i % 7), -0.3 + 0.02 * double(i % 5));
    p.a[i] = Vec<2>(-0.5, 0.25 * double(i % 3));
    p.m[i] = 1.0;
    p.rho[i] = 1.0 + 0.001 * double(i);
    p.u[i] = 2.0;
    p.h[i] = 0.01;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

// Independent description of the fluid region of the step floor: above y = 0 and outside the
// step {x > 0.6, y < 0.2}.
bool in_step_fluid(const Vec<2>& x) {
  return x[1] > 0.0 && !(x[0] > 0.6 && x[1] < 0.2);
}

TEST(PolygonWallGhosts, FlatWallImagesMirrorPositionsAndReflectVelocities) {
  const std::vector<Body> bodies{Body{"floor", {Vec<2>(2, 0), Vec<2>(-1, 0)}, false}};
  auto p = fluid_at({Vec<2>(0.3, 0.02), Vec<2>(0.5, 0.5), Vec<2>(0.7, 0.049)}, bodies);
  PolygonWallGhosts walls;
  ASSERT_EQ(walls.make(p, 3, bodies, 0.05), 2u);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(walls.parents()[0], 0u);
  EXPECT_EQ(walls.parents()[1], 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const std::size_t i = 3 + g, j = walls.parents()[g];
    EXPECT_TRUE(close_abs(p.x[i][0], p.x[j][0], 1e-15, "x along the wall"));
    EXPECT_TRUE(close_abs(p.x[i][1], -p.x[j][1], 1e-15, "y mirrored"));
    EXPECT_TRUE(close_abs(p.v[i][0], p.v[j][0], 1e-15, "v_t kept"));
    EXPECT_TRUE(close_abs(p.v[i][1], -p.v[j][1], 1e-15, "v_n reversed"));
    EXPECT_TRUE(close_abs(p.a[i][1], -p.a[j][1], 1e-15, "a_n reversed"));
    EXPECT_EQ(p.rho[i], p.rho[j]);
    EXPECT_EQ(p.id[i], polygon_ghost_id(p.id[j], 0));
    EXPECT_LT(p.id[i], 0);
  }
  // Parents move and change: update() follows.
  p.x[2] = Vec<2>(0.71, 0.03);
  p.v[2] = Vec<2>(0.0, -2.0);
  p.rho[2] = 7.0;
  walls.update(p);
  EXPECT_TRUE(close_abs(p.x[4][1], -0.03, 1e-15, "ghost follows its parent"));
  EXPECT_TRUE(close_abs(p.v[4][1], 2.0, 1e-15, "ghost velocity follows"));
  EXPECT_EQ(p.rho[4], 7.0);
  p.resize(4);
  EXPECT_THROW(walls.update(p), std::logic_error);
}

TEST(PolygonWallGhosts, InclinedWallImageIsTheMirrorAcrossTheLine) {
  const double theta = 30.0 * std::numbers::pi / 180.0;
  const Body ramp = test::wedge_floor(30.0, 0.0);
  const std::vector<Body> bodies{ramp};
  // A point 0.02 above the ramp, normal to it, at 0.5 along it.
  const Vec<2> n(-std::sin(theta), std::cos(theta));
  const Vec<2> foot(0.5 * std::cos(theta), 0.5 * std::sin(theta));
  auto p = fluid_at({foot + 0.02 * n}, bodies);
  p.v[0] = Vec<2>(std::cos(theta), std::sin(theta)) + 0.1 * n;  // along the wall, plus a bit
  PolygonWallGhosts walls;
  ASSERT_EQ(walls.make(p, 1, bodies, 0.05), 1u);
  EXPECT_TRUE(close_abs((p.x[1] - (foot - 0.02 * n)).norm(), 0.0, 1e-15, "mirror position"));
  EXPECT_TRUE(close_abs(p.v[1].dot(n), -0.1, 1e-15, "normal velocity reversed"));
  EXPECT_TRUE(close_abs(p.v[1].dot(Vec<2>(std::cos(theta), std::sin(theta))), 1.0, 1e-15,
                        "tangential velocity kept"));
}

// Step foot (concave, 90 deg): two single images and one double; step top (convex): one image,
// across the wall the particle faces; a particle in the fan above the corner: none.
TEST(PolygonWallGhosts, StepCornersGetTheRightImages) {
  const std::vector<Body> bodies{test::step_floor()};
  auto p = fluid_at(
      {Vec<2>(0.58, 0.01), Vec<2>(0.59, 0.19), Vec<2>(0.61, 0.21), Vec<2>(0.59, 0.21)}, bodies);
  ASSERT_EQ(p.size(), 4u);
  PolygonWallGhosts walls;
  walls.make(p, 4, bodies, 0.05);
  std::vector<std::vector<Vec<2>>> images(4);
  for (std::size_t g = 0; g < walls.size(); ++g) {
    images[walls.parents()[g]].push_back(p.x[4 + g]);
  }
  ASSERT_EQ(images[0].size(), 3u);  // floor, face, double
  std::set<std::pair<long, long>> at_foot;
  for (const auto& x : images[0])
    at_foot.insert({std::lround(x[0] * 1e6), std::lround(x[1] * 1e6)});
  EXPECT_EQ(at_foot,
            (std::set<std::pair<long, long>>{{580000, -10000}, {620000, 10000}, {620000, -10000}}));
  // Below the top corner, left of the face: the face image (0.61, 0.19) is nearer the top
  // segment, which owns that point (rule 2), so only the particle above the top makes it.
  ASSERT_EQ(images[1].size(), 0u);
  ASSERT_EQ(images[2].size(), 1u);
  EXPECT_TRUE(close_abs((images[2][0] - Vec<2>(0.61, 0.19)).norm(), 0.0, 1e-15, "top image"));
  EXPECT_EQ(images[3].size(), 0u);  // the fan: both mirrors would land in the fluid
}

// (c) of the issue: no ghost lies in the fluid, for many particles around every kind of wall.
TEST(PolygonWallGhosts, NoGhostLiesInTheFluid) {
  const std::vector<Body> bodies{
      test::step_floor(), test::diamond(Vec<2>(1.5, 0.6), 0.15),
      Body{"triangle", {Vec<2>(2.2, 0.4), Vec<2>(2.6, 0.45), Vec<2>(2.3, 0.75)}, true}};
  auto p = fluid_at(scattered(20000, Vec<2>(-0.2, -0.1), Vec<2>(3.2, 1.0)), bodies);
  const std::size_t n = p.size();
  PolygonWallGhosts walls;
  const std::size_t made = walls.make(p, n, bodies, 0.04);
  EXPECT_GT(made, 1000u);
  std::set<std::int64_t> ids;
  for (std::size_t g = 0; g < made; ++g) {
    const Vec<2>& x = p.x[n + g];
    const WallMirror& m = walls.mirrors()[walls.mirror_of()[g]];
    // Inside its own body, by an independent test for each body.
    bool in_body = false;
    if (m.body == 0) in_body = !in_step_fluid(x) && x[1] != 0.0;
    if (m.body > 0) in_body = inside_polygon(bodies[m.body].points, x);
    EXPECT_TRUE(in_body) << "ghost " << g << " at " << x.transpose() << " is in the fluid (body "
                         << m.body << ", segment " << m.segment << ", parent "
                         << p.x[walls.parents()[g]].transpose() << ")";
    ids.insert(p.id[n + g]);
    // Near the body: a single image is as far behind the wall as its parent is in front (less
    // than reach); a double image at a 90 deg corner at most sqrt(2) reach from the corner.
    EXPECT_LT(locate(bodies[m.body], x).distance, (m.is_double() ? std::sqrt(2.0) : 1.0) * 0.04);
  }
  EXPECT_EQ(ids.size(), made) << "ghost ids not unique";
}

// The continuum form of the corner rules: every point q of the body near a corner (within 0.9
// reach) is the image of exactly one fluid point, so the ghosts tile the region behind the walls
// once: no gap, no double cover. For each mirror map m the only candidate parent is m^-1(q); a
// particle is placed there and make() is asked whether it produces q. Covers the step's foot
// (concave 90 deg) and top (convex 270), the wedge ramp start (concave 160 and 150 deg) and top
// (convex 200 and 210) and the diamond's corners (convex 270, walls at 45 deg).
TEST(PolygonWallGhosts, ImagesCoverTheBodyNearEveryCornerExactlyOnce) {
  const double reach = 0.05;
  const double deg = std::numbers::pi / 180.0;
  auto wedge = [&](double theta) {
    const double top = 0.3 * std::tan(theta * deg);
    return Body{"wedge", {Vec<2>(2, top), Vec<2>(0.7, top), Vec<2>(0.4, 0), Vec<2>(-1, 0)}, false};
  };
  const std::vector<Body> cases{test::step_floor(), wedge(20.0), wedge(30.0),
                                test::diamond(Vec<2>(0.5, 0.5), 0.2)};
  for (const Body& body : cases) {
    const std::vector<Body> bodies{body};
    ParticleSet<2> probe;
    probe.resize(1);
    PolygonWallGhosts walls;
    probe.x[0] = Vec<2>(-5, 5);  // far away: make() only to get the mirror maps
    walls.make(probe, 1, bodies, reach);
    const std::vector<WallMirror> maps(walls.mirrors().begin(), walls.mirrors().end());
    for (std::size_t k = 0; k < body.points.size(); ++k) {
      if (body.corner(k) == CornerKind::end || body.corner(k) == CornerKind::flat) continue;
      const Vec<2> corner = body.points[k];
      int sampled = 0;
      for (std::size_t s = 0; s < 4000 && sampled < 400; ++s) {
        const double r = 0.9 * reach * std::sqrt(std::fmod(0.5 + 0.7548776662466927 * s, 1.0));
        const double phi = 2 * std::numbers::pi * std::fmod(0.5 + 0.5698402909980532 * s, 1.0);
        const Vec<2> q = corner + r * Vec<2>(std::cos(phi), std::sin(phi));
        const BodyLocation where = locate(body, q);
        if (!where.inside || where.distance < 1e-6) continue;
        ++sampled;
        // Distinct parents that produce q (at a 90 deg corner both double maps are the same).
        std::vector<Vec<2>> parents;
        for (const WallMirror& m : maps) {
          // m^-1(q) = L^T (q - offset): L is orthogonal.
          const Vec<2> d = q - m.offset;
          const Vec<2> parent(m.linear[0] * d[0] + m.linear[2] * d[1],
                              m.linear[1] * d[0] + m.linear[3] * d[1]);
          if (inside(body, parent)) continue;
          probe.resize(1);
          probe.x[0] = parent;
          walls.make(probe, 1, bodies, reach);
          bool produces = false;
          for (std::size_t g = 0; g < walls.size(); ++g) {
            produces = produces || (probe.x[1 + g] - q).norm() < 1e-12;
          }
          bool seen = false;
          for (const auto& x : parents) seen = seen || (x - parent).norm() < 1e-12;
          if (produces && !seen) parents.push_back(parent);
        }
        ASSERT_EQ(parents.size(), 1u)
            << body.name << " corner " << k << " (fluid angle " << body.fluid_angle(k) / deg
            << " deg): point " << q.transpose();
      }
      EXPECT_EQ(sampled, 400) << body.name << " corner " << k;
    }
  }
}

TEST(PolygonWallGhosts, ParentsInsideABodyAreRejected) {
  const std::vector<Body> bodies{test::step_floor()};
  auto p = fluid_at({Vec<2>(0.3, 0.02)}, bodies);
  p.x[0] = Vec<2>(0.3, -0.01);
  PolygonWallGhosts walls;
  EXPECT_THROW(walls.make(p, 1, bodies, 0.05), std::invalid_argument);
  EXPECT_THROW(walls.make(p, 2, bodies, 0.05), std::invalid_argument);
  p.x[0] = Vec<2>(0.3, 0.02);
  EXPECT_THROW(walls.make(p, 1, bodies, 0.0), std::invalid_argument);
  const std::vector<Body> bad{Body{"cw", {Vec<2>(0, 0), Vec<2>(0, 1), Vec<2>(1, 0)}, true}};
  EXPECT_THROW(walls.make(p, 1, bad, 0.05), std::invalid_argument);
}

// Ghost layers stack: polygon images of an outflow layer (the step top runs out through the
// exit), appended after it; ids stay distinct from the outflow ghosts'.
TEST(PolygonWallGhosts, ImagesOfAnOutflowLayerAreAppendedAfterIt) {
  const std::vector<Body> bodies{test::step_floor()};
  auto p = fluid_at({Vec<2>(2.95, 0.21), Vec<2>(2.5, 0.5)}, bodies);
  OutflowBoundary<2> outflow(OutflowSpec<2>{0, 1, 3.0, 0.0, 0.0});
  ASSERT_EQ(outflow.make_ghosts(p, 2, 0.1), 1u);  // (3.05, 0.21)
  PolygonWallGhosts walls;
  ASSERT_EQ(walls.make(p, p.size(), bodies, 0.05), 2u);
  EXPECT_EQ(walls.offset(), 3u);
  EXPECT_EQ(walls.parents()[1], 2u);  // the outflow ghost's image
  EXPECT_TRUE(close_abs((p.x[4] - Vec<2>(3.05, 0.19)).norm(), 0.0, 1e-14, "image of a ghost"));
  p.x[0][1] = 0.22;
  outflow.update(p);
  walls.update(p);
  EXPECT_TRUE(close_abs(p.x[4][1], 0.18, 1e-14, "stacked updates in order"));
  // Images of ghosts (negative parent ids) get ids at the bottom of the range: still negative.
  EXPECT_LT(p.id[4], 0);
  EXPECT_NE(p.id[3], p.id[4]);
  EXPECT_EQ(p.id[4], polygon_ghost_id(outflow_ghost_id(p.id[0]), 0));
}

// (c): particles pushed into the bodies are reflected out, velocity reflected, and counted.
TEST(ReflectOutOfBodies, EveryParticleEndsOutsideWithReflectedVelocity) {
  const std::vector<Body> bodies{
      test::step_floor(), test::diamond(Vec<2>(1.5, 0.6), 0.15),
      Body{"triangle", {Vec<2>(2.2, 0.4), Vec<2>(2.6, 0.45), Vec<2>(2.3, 0.75)}, true}};
  auto p = fluid_at(scattered(5000, Vec<2>(-0.2, 0.0), Vec<2>(3.2, 1.0)), bodies);
  const std::size_t n = p.size();
  // A drift of up to 0.03 along fixed directions: some particles end up inside a body.
  for (std::size_t i = 0; i < n; ++i) {
    const double phi = 2.0 * std::numbers::pi * std::fmod(0.618034 * double(i), 1.0);
    p.v[i] = Vec<2>(std::cos(phi), std::sin(phi));
    p.x[i] += 0.03 * p.v[i];
  }
  std::size_t inside_before = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const Body& b : bodies) inside_before += inside(b, p.x[i]) ? 1 : 0;
  }
  ASSERT_GT(inside_before, 50u);
  const auto before = p;
  const std::size_t reflections = reflect_out_of_bodies(p, n, bodies);
  EXPECT_GE(reflections, inside_before);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const Body& b : bodies) ASSERT_FALSE(inside(b, p.x[i])) << "particle " << i;
    ASSERT_TRUE(in_step_fluid(p.x[i])) << p.x[i].transpose();
    ASSERT_FALSE(inside_polygon(bodies[1].points, p.x[i])
                 || inside_polygon(bodies[2].points, p.x[i]));
    if (p.x[i] != before.x[i]) {
      ++moved;
      EXPECT_TRUE(close_abs(p.v[i].norm(), 1.0, 1e-14, "specular: speed kept"));
    } else {
      EXPECT_EQ(p.v[i], before.v[i]);
    }
  }
  EXPECT_EQ(moved, inside_before);
  EXPECT_EQ(reflect_out_of_bodies(p, n, bodies), 0u);
}

TEST(ReflectOutOfBodies, BehindAConcaveCornerTakesTwoReflections) {
  const std::vector<Body> bodies{test::step_floor()};
  ParticleSet<2> p;
  p.resize(1);
  p.x[0] = Vec<2>(0.61, -0.01);  // behind the floor and the step face
  p.v[0] = Vec<2>(1.0, -1.0);
  EXPECT_EQ(reflect_out_of_bodies(p, 1, bodies), 2u);
  EXPECT_TRUE(close_abs((p.x[0] - Vec<2>(0.59, 0.01)).norm(), 0.0, 1e-15, "corner reflection"));
  EXPECT_TRUE(close_abs((p.v[0] - Vec<2>(-1.0, 1.0)).norm(), 0.0, 1e-15, "both reversed"));
}

}  // namespace
}  // namespace shockbench::solver
