#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/segment_geometry.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

TEST(SegmentGeometry, ClosestPointAndDistanceByHand) {
  const Segment s{Vec<2>(0, 0), Vec<2>(2, 0)};
  EXPECT_TRUE(close_abs(s.closest_parameter(Vec<2>(0.5, 1)), 0.25, 1e-15, "interior foot"));
  EXPECT_EQ(s.closest_parameter(Vec<2>(-1, 1)), 0.0);
  EXPECT_EQ(s.closest_parameter(Vec<2>(3, -1)), 1.0);
  EXPECT_TRUE(close_abs(s.distance(Vec<2>(0.5, 1)), 1.0, 1e-15, "perpendicular distance"));
  EXPECT_TRUE(close_abs(s.distance(Vec<2>(3, -1)), std::sqrt(2.0), 1e-15, "distance to end"));
  // Body on the left of a -> b: the fluid normal points to -y, the signed distance is > 0 there.
  EXPECT_TRUE(close_abs(s.right_normal()[1], -1.0, 1e-15, "right normal"));
  EXPECT_TRUE(close_abs(s.line_distance(Vec<2>(7, -0.5)), 0.5, 1e-15, "line distance fluid"));
  EXPECT_TRUE(close_abs(s.line_distance(Vec<2>(7, 0.5)), -0.5, 1e-15, "line distance body"));
}

TEST(SegmentGeometry, MirrorAcrossAnInclinedLine) {
  const double theta = 30.0 * std::numbers::pi / 180.0;
  const Segment s{Vec<2>(1, 1), Vec<2>(1 + std::cos(theta), 1 + std::sin(theta))};
  const Vec<2> p(1.3, 0.2);
  const Vec<2> g = s.mirror(p);
  // The midpoint lies on the line, the displacement is along the normal, and it is an
  // involution.
  const Vec<2> mid = 0.5 * (p + g);
  EXPECT_TRUE(close_abs(s.line_distance(mid), 0.0, 1e-15, "midpoint on the line"));
  EXPECT_TRUE(close_abs(std::abs((g - p).normalized().dot(s.right_normal())), 1.0, 1e-15,
                        "displacement along the normal"));
  EXPECT_TRUE(close_abs(s.line_distance(g), -s.line_distance(p), 1e-15, "opposite side"));
  EXPECT_TRUE(close_abs((s.mirror(g) - p).norm(), 0.0, 1e-15, "mirror twice"));
  const Vec<2> v(2.0, -1.0);
  const Vec<2> r = reflect_vector(v, s.right_normal());
  EXPECT_TRUE(close_abs(r.dot(s.right_normal()), -v.dot(s.right_normal()), 1e-15, "v_n reversed"));
  EXPECT_TRUE(close_abs(r.dot(s.unit_tangent()), v.dot(s.unit_tangent()), 1e-15, "v_t kept"));
}

TEST(SegmentGeometry, SignedAreaAndPointInPolygon) {
  std::vector<Vec<2>> square{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(0, 1)};
  EXPECT_TRUE(close_abs(signed_area(square), 1.0, 1e-15, "ccw unit square"));
  const std::vector<Vec<2>> cw(square.rbegin(), square.rend());
  EXPECT_TRUE(close_abs(signed_area(cw), -1.0, 1e-15, "cw unit square"));
  // An L shape: the unit square without its upper right quarter; area 3/4.
  const std::vector<Vec<2>> ell{Vec<2>(0, 0),     Vec<2>(1, 0),   Vec<2>(1, 0.5),
                                Vec<2>(0.5, 0.5), Vec<2>(0.5, 1), Vec<2>(0, 1)};
  EXPECT_TRUE(close_abs(signed_area(ell), 0.75, 1e-15, "L shape area"));
  for (int i = 0; i < 23; ++i) {
    for (int j = 0; j < 23; ++j) {
      const Vec<2> p(-0.05 + 0.05 * i + 0.0123, -0.05 + 0.05 * j + 0.0071);
      const bool in_square = p[0] > 0 && p[0] < 1 && p[1] > 0 && p[1] < 1;
      const bool in_ell = in_square && !(p[0] > 0.5 && p[1] > 0.5);
      EXPECT_EQ(inside_polygon(ell, p), in_ell) << p.transpose();
      EXPECT_EQ(inside_polygon(cw, p), in_square) << p.transpose();  // either orientation
    }
  }
}

TEST(SegmentGeometry, SegmentIntersection) {
  const Segment s{Vec<2>(0, 0), Vec<2>(1, 1)};
  EXPECT_TRUE(segments_intersect(s, {Vec<2>(0, 1), Vec<2>(1, 0)}));       // crossing
  EXPECT_TRUE(segments_intersect(s, {Vec<2>(1, 1), Vec<2>(2, 0)}));       // shared end
  EXPECT_TRUE(segments_intersect(s, {Vec<2>(0.5, 0.5), Vec<2>(2, 2)}));   // collinear overlap
  EXPECT_TRUE(segments_intersect(s, {Vec<2>(0.5, 0.5), Vec<2>(1, 0)}));   // T junction
  EXPECT_FALSE(segments_intersect(s, {Vec<2>(1.5, 1.5), Vec<2>(2, 2)}));  // collinear apart
  EXPECT_FALSE(segments_intersect(s, {Vec<2>(0, 0.5), Vec<2>(0.5, 1)}));  // parallel
  EXPECT_FALSE(segments_intersect(s, {Vec<2>(0.6, 0.5), Vec<2>(2, 0)}));  // would cross beyond
}

}  // namespace
}  // namespace shockbench::solver
