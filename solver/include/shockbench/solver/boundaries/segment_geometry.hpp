#pragma once
// Plane geometry of straight wall segments (2D): closest points, distances, mirror images across
// a segment's line, and the polygon area and point-in-polygon tests that validate bodies.
//
// Orientation convention (body.hpp): walking from a to b, the body is on the left and the fluid
// on the right, so right_normal() points into the fluid. A counter-clockwise polygon then has its
// inside on the left of every edge.

#include <algorithm>
#include <cmath>
#include <span>

#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

// z-component of the cross product a x b (> 0: b is counter-clockwise from a).
inline double cross(const Vec<2>& a, const Vec<2>& b) {
  return a[0] * b[1] - a[1] * b[0];
}

struct Segment {
  Vec<2> a = Vec<2>::Zero();
  Vec<2> b = Vec<2>::Zero();

  Vec<2> direction() const { return b - a; }
  double length() const { return direction().norm(); }
  Vec<2> unit_tangent() const { return direction() / length(); }
  // Unit normal on the right of a -> b: out of the body, into the fluid.
  Vec<2> right_normal() const {
    const Vec<2> t = unit_tangent();
    return Vec<2>(t[1], -t[0]);
  }

  // Parameter s in [0, 1] of the point a + s (b - a) closest to p.
  double closest_parameter(const Vec<2>& p) const {
    const Vec<2> d = direction();
    return std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  }
  Vec<2> closest_point(const Vec<2>& p) const { return a + closest_parameter(p) * direction(); }
  double distance(const Vec<2>& p) const { return (p - closest_point(p)).norm(); }
  // Signed distance from the infinite line through a and b: > 0 on the right (fluid side).
  double line_distance(const Vec<2>& p) const { return (p - a).dot(right_normal()); }
  // Mirror image of p across the line through a and b.
  Vec<2> mirror(const Vec<2>& p) const {
    const Vec<2> n = right_normal();
    return p - 2.0 * (p - a).dot(n) * n;
  }
};

// v - 2 (v . n) n for a unit normal n: a velocity (or any vector) reflected at a wall.
inline Vec<2> reflect_vector(const Vec<2>& v, const Vec<2>& unit_normal) {
  return v - 2.0 * v.dot(unit_normal) * unit_normal;
}

// Shoelace area of the closed polygon through the points: > 0 for counter-clockwise order.
double signed_area(std::span<const Vec<2>> polygon);

// Even-odd (crossing-number) test: true if p lies inside the closed polygon. Points exactly on
// an edge may go either way.
bool inside_polygon(std::span<const Vec<2>> polygon, const Vec<2>& p);

// True if the closed segments s and t share a point (crossing, touching or overlapping).
bool segments_intersect(const Segment& s, const Segment& t);

}  // namespace shockbench::solver
