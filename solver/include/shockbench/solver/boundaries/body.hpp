#pragma once
// A solid body in 2D described by its outline: a closed polygon, or an open polyline of wall
// segments (a floor with a step, the bottom wall and ramp of a wedge).
//
// Orientation: walking along the points, the body is on the LEFT and the fluid on the right.
//   closed   counter-clockwise polygon; the body is its inside.
//   open     the body is the region to the left of the polyline; the polyline must reach beyond
//            every particle and ghost near it (e.g. past the inflow buffer and the outflow
//            layer), since beyond its ends the side is taken from the end segments' lines.
// Examples (docs/method.md sec. 4.1, 4.2), walking right to left with the ground below on the left:
//   Mach 3 step, floor and step as one wall: {(3.5, 0.2), (0.6, 0.2), (0.6, 0), (-0.5, 0)}
//   20 deg wedge from x = 0.2:               {(2.5, 0.2 + 2.3 tan 20deg), (0.2, 0), (-0.5, 0)}
//
// Corners as seen from the fluid (the angle on the fluid side, 360 deg minus the body's angle):
//   convex   fluid angle > 180 deg: the body turns left there (the step's top corner);
//   concave  fluid angle < 180 deg: the body turns right (the foot of the step, 90 deg; the
//            start of a wedge ramp of angle theta, 180 - theta deg);
//   flat     collinear segments; end: the free end of an open polyline.
// YAML parsing lives elsewhere; this is the validated geometry.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <shockbench/solver/boundaries/segment_geometry.hpp>

namespace shockbench::solver {

enum class CornerKind { convex, concave, flat, end };

struct Body {
  std::string name;            // used in messages, e.g. "step"
  std::vector<Vec<2>> points;  // outline, body on the left (counter-clockwise if closed)
  bool closed = true;

  // Throws std::invalid_argument naming the body and the problem: fewer than 2 points (3 if
  // closed), a coordinate that is not finite, a zero-length segment, a closed polygon that is
  // not counter-clockwise (signed area <= 0), or segments that cross or touch other than at
  // their shared vertex.
  void validate() const;

  std::size_t segment_count() const { return closed ? points.size() : points.size() - 1; }
  // Segment s runs from points[s] to points[s + 1] (closed: the last one back to points[0]).
  Segment segment(std::size_t s) const { return {points[s], points[(s + 1) % points.size()]}; }
  // The corner at points[k], between segment k - 1 (cyclically, if closed) and segment k.
  CornerKind corner(std::size_t k) const;
  // Interior angle on the fluid side at points[k], in radians (pi for flat; 0 for an end).
  double fluid_angle(std::size_t k) const;
};

// Where a point is relative to a body: the nearest segment (lowest index on ties), the distance
// to the outline, and whether the point is inside the body (strictly: a point on the outline is
// outside). The side is the sign of (p - q) . n for the nearest outline point q, with n the
// segment's fluid normal, or at a vertex the sum of the two adjacent normals (the pseudo-normal,
// which gives the correct side for any point whose nearest outline point is the vertex); beyond
// the end of an open polyline, the end segment's normal.
struct BodyLocation {
  std::size_t segment = 0;
  double distance = 0.0;
  bool inside = false;
};
BodyLocation locate(const Body& body, const Vec<2>& p);

// A body's outline with what locate() reads precomputed: each segment's start, direction,
// squared length and fluid normal, and the pseudo-normals at its ends. locate(body, p) derives
// them on every call (a square root and a division per segment, an integer division per
// index); the drift's reflections locate every real particle every step and keep one of these
// per body instead. Same arithmetic, so the same location bit for bit.
class BodyOutline {
 public:
  explicit BodyOutline(const Body& body);
  BodyLocation locate(const Vec<2>& p) const;
  const Body& body() const { return body_; }

 private:
  Body body_;
  std::vector<Vec<2>> start_, end_, direction_, normal_;
  std::vector<double> length2_;
  // Side normals when the nearest point is segment s's start or end vertex (the pseudo-normal,
  // or the segment's own normal at the free end of an open polyline), and that vertex's use.
  std::vector<Vec<2>> start_normal_, end_normal_;
  std::vector<std::uint8_t> start_vertex_, end_vertex_;
};

// One-off tests (each builds the body's outline). A loop over many points builds the outlines
// once and asks them.
inline bool inside(const Body& body, const Vec<2>& p) {
  return locate(body, p).inside;
}

// True if p lies inside any of the bodies.
inline bool inside_any(std::span<const BodyOutline> outlines, const Vec<2>& p) {
  for (const auto& o : outlines) {
    if (o.locate(p).inside) return true;
  }
  return false;
}
inline bool inside_any(std::span<const Body> bodies, const Vec<2>& p) {
  for (const auto& b : bodies) {
    if (inside(b, p)) return true;
  }
  return false;
}

}  // namespace shockbench::solver
