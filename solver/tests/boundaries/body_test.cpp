#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/wall_bodies.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/body.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

// validate() throws std::invalid_argument whose message contains `what`.
void expect_rejected(const Body& body, const std::string& what) {
  try {
    body.validate();
    ADD_FAILURE() << "body accepted; expected: " << what;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'" + body.name + "'"), std::string::npos) << e.what();
  }
}

TEST(Body, ValidationNamesTheProblem) {
  EXPECT_NO_THROW(test::step_floor().validate());
  EXPECT_NO_THROW(test::wedge_floor(20.0).validate());
  EXPECT_NO_THROW(test::diamond(Vec<2>(0.5, 0.5), 0.2).validate());
  expect_rejected(Body{"dot", {Vec<2>(0, 0)}, false}, "at least 2 points");
  expect_rejected(Body{"sliver", {Vec<2>(0, 0), Vec<2>(1, 0)}, true}, "at least 3 points");
  expect_rejected(Body{"stutter", {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 0), Vec<2>(2, 1)}, false},
                  "segment 1 (points 1 and 2) has zero length");
  expect_rejected(Body{"nan", {Vec<2>(0, 0), Vec<2>(std::nan(""), 0)}, false}, "not finite");
  expect_rejected(Body{"clockwise", {Vec<2>(0, 0), Vec<2>(0, 1), Vec<2>(1, 1), Vec<2>(1, 0)}, true},
                  "not counter-clockwise");
  // A bow tie has zero signed area, and its edges cross.
  expect_rejected(Body{"bowtie", {Vec<2>(0, 0), Vec<2>(1, 1), Vec<2>(1, 0), Vec<2>(0, 1)}, true},
                  "not counter-clockwise");
  // Positive area, but the edge from (3, 2) to (1, -1) crosses the first one.
  expect_rejected(
      Body{
          "figure8", {Vec<2>(0, 0), Vec<2>(3, 0), Vec<2>(3, 2), Vec<2>(1, -1), Vec<2>(0, 2)}, true},
      "cross or touch");
  expect_rejected(Body{"spike", {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0.5, 0)}, false}, "fold back");
  expect_rejected(Body{"zigzag", {Vec<2>(0, 0), Vec<2>(2, 0), Vec<2>(2, 1), Vec<2>(1, -1)}, false},
                  "cross or touch");
}

TEST(Body, CornerKindsAndFluidAnglesOfTheBenchmarkWalls) {
  const Body step = test::step_floor();
  EXPECT_EQ(step.corner(0), CornerKind::end);
  EXPECT_EQ(step.corner(1), CornerKind::convex);   // the step's top corner
  EXPECT_EQ(step.corner(2), CornerKind::concave);  // its foot
  EXPECT_EQ(step.corner(3), CornerKind::end);
  const double deg = std::numbers::pi / 180.0;
  EXPECT_TRUE(close_abs(step.fluid_angle(1), 270 * deg, 1e-14, "step top: 270 deg of fluid"));
  EXPECT_TRUE(close_abs(step.fluid_angle(2), 90 * deg, 1e-14, "step foot: 90 deg of fluid"));
  const Body wedge = test::wedge_floor(20.0);
  EXPECT_EQ(wedge.corner(1), CornerKind::concave);  // ramp start
  EXPECT_TRUE(close_abs(wedge.fluid_angle(1), 160 * deg, 1e-14, "ramp start: 180 - theta"));
  const Body flat{"flat", {Vec<2>(1, 0), Vec<2>(0.5, 0), Vec<2>(0, 0)}, false};
  EXPECT_EQ(flat.corner(1), CornerKind::flat);
  const Body d = test::diamond(Vec<2>(0, 0), 1.0);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(d.corner(k), CornerKind::convex);
    EXPECT_TRUE(close_abs(d.fluid_angle(k), 270 * deg, 1e-14, "diamond corner"));
  }
}

// The side test of locate() (pseudo-normals) against the crossing number on closed polygons,
// and against the half-plane description of the open floor with a step.
TEST(Body, InsideAgreesWithCrossingNumberAndWithTheStepGeometry) {
  const Body star{"star", {}, true};
  Body s = star;
  for (int k = 0; k < 10; ++k) {  // a 5-pointed star: convex and concave corners
    const double r = k % 2 == 0 ? 0.4 : 0.17;
    const double phi = std::numbers::pi / 2 + k * std::numbers::pi / 5;
    s.points.push_back(Vec<2>(0.5 + r * std::cos(phi), 0.5 + r * std::sin(phi)));
  }
  ASSERT_NO_THROW(s.validate());
  const Body step = test::step_floor();
  int checked = 0;
  for (int i = 0; i < 101; ++i) {
    for (int j = 0; j < 101; ++j) {
      const Vec<2> p(0.0033 + 0.01 * i, 0.0071 + 0.01 * j);
      const BodyLocation where = locate(s, p);
      // Distance: the smallest over the segments.
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < s.segment_count(); ++k) d = std::min(d, s.segment(k).distance(p));
      ASSERT_TRUE(close_abs(where.distance, d, 1e-15, "distance to the outline"));
      if (d > 1e-9) {
        ASSERT_EQ(where.inside, inside_polygon(s.points, p)) << p.transpose();
        ++checked;
      }
      // The step: body = {y < 0} united with {x > 0.6, y < 0.2}, away from its free ends.
      const Vec<2> q(-0.4 + 0.038 * i, -0.3 + 0.009 * j);
      const bool in_step = q[1] < 0.0 || (q[0] > 0.6 && q[1] < 0.2);
      ASSERT_EQ(inside(step, q), in_step) << q.transpose();
    }
  }
  EXPECT_GT(checked, 10000);
}

// inside_any: inside one of several bodies, against each body's own test.
TEST(Body, InsideAnyIsTheUnionOfTheBodies) {
  const std::vector<Body> bodies = {test::diamond(Vec<2>(0, 0), 1.0),
                                    test::diamond(Vec<2>(3, 0), 1.0)};
  EXPECT_TRUE(inside_any(bodies, Vec<2>(0.1, 0.1)));
  EXPECT_TRUE(inside_any(bodies, Vec<2>(3.1, -0.1)));
  EXPECT_FALSE(inside_any(bodies, Vec<2>(1.5, 0.0)));
  EXPECT_FALSE(inside_any(std::span<const Body>{}, Vec<2>(0.0, 0.0)));
  EXPECT_FALSE(inside_any(std::span<const BodyOutline>{}, Vec<2>(0.0, 0.0)));
  const std::vector<BodyOutline> outlines(bodies.begin(), bodies.end());
  for (int i = 0; i < 50; ++i) {
    const Vec<2> p(-1.5 + 0.11 * i, 0.37 - 0.013 * i);
    EXPECT_EQ(inside_any(bodies, p), inside(bodies[0], p) || inside(bodies[1], p)) << p.transpose();
    EXPECT_EQ(inside_any(std::span<const BodyOutline>(outlines), p), inside_any(bodies, p))
        << p.transpose();
  }
}

TEST(Body, PointsOnTheOutlineAreOutside) {
  const Body d = test::diamond(Vec<2>(0, 0), 1.0);
  EXPECT_FALSE(inside(d, Vec<2>(1, 0)));      // a vertex
  EXPECT_FALSE(inside(d, Vec<2>(0.5, 0.5)));  // an edge midpoint
  EXPECT_TRUE(inside(d, Vec<2>(0.49, 0.49)));
  EXPECT_FALSE(inside(d, Vec<2>(0.51, 0.51)));
}

}  // namespace
}  // namespace shockbench::solver
