#include <shockbench/solver/boundaries/segment_geometry.hpp>

namespace shockbench::solver {

double signed_area(std::span<const Vec<2>> polygon) {
  const std::size_t n = polygon.size();
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

bool inside_polygon(std::span<const Vec<2>> polygon, const Vec<2>& p) {
  // Count the edges crossed by the ray from p towards +x (half-open rule on the y-range, so a
  // vertex on the ray is counted once).
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>& a = polygon[i];
    const Vec<2>& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const double x_cross = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (p[0] < x_cross) inside = !inside;
    }
  }
  return inside;
}

namespace {

// Orientation of c relative to the line a -> b: +1 left, -1 right, 0 collinear.
int orientation(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  const double z = cross(b - a, c - a);
  return (z > 0.0) - (z < 0.0);
}

// c collinear with a, b: is it within their bounding box?
bool on_segment(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0])
         && std::min(a[1], b[1]) <= c[1] && c[1] <= std::max(a[1], b[1]);
}

}  // namespace

bool segments_intersect(const Segment& s, const Segment& t) {
  const int o1 = orientation(s.a, s.b, t.a);
  const int o2 = orientation(s.a, s.b, t.b);
  const int o3 = orientation(t.a, t.b, s.a);
  const int o4 = orientation(t.a, t.b, s.b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(s.a, s.b, t.a)) || (o2 == 0 && on_segment(s.a, s.b, t.b))
         || (o3 == 0 && on_segment(t.a, t.b, s.a)) || (o4 == 0 && on_segment(t.a, t.b, s.b));
}

}  // namespace shockbench::solver
