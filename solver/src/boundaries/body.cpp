#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/body.hpp>

namespace shockbench::solver {
namespace {

[[noreturn]] void reject(const Body& body, const std::string& problem) {
  throw std::invalid_argument("body '" + (body.name.empty() ? std::string("unnamed") : body.name)
                              + "': " + problem);
}

// Two segments are adjacent when they share a vertex of the outline.
bool adjacent(const Body& body, std::size_t s, std::size_t t) {
  const std::size_t n = body.segment_count();
  if (s > t) std::swap(s, t);
  if (t == s + 1) return true;
  return body.closed && s == 0 && t == n - 1;
}

}  // namespace

void Body::validate() const {
  const std::size_t minimum = closed ? 3 : 2;
  if (points.size() < minimum) {
    reject(*this, std::string(closed ? "a closed polygon" : "an open polyline") + " needs at least "
                      + std::to_string(minimum) + " points (got " + std::to_string(points.size())
                      + ")");
  }
  double extent = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!std::isfinite(points[k][0]) || !std::isfinite(points[k][1])) {
      reject(*this, "point " + std::to_string(k) + " is not finite");
    }
    extent = std::max(extent, (points[k] - points[0]).norm());
  }
  const double tiny = 1e-12 * extent;
  for (std::size_t s = 0; s < segment_count(); ++s) {
    if (!(segment(s).length() > tiny)) {
      reject(*this, "segment " + std::to_string(s) + " (points " + std::to_string(s) + " and "
                        + std::to_string((s + 1) % points.size()) + ") has zero length");
    }
  }
  if (closed) {
    const double area = signed_area(points);
    if (!(area > 0.0)) {
      reject(*this, "the closed polygon is not counter-clockwise (signed area "
                        + std::to_string(area) + "); list its points counter-clockwise");
    }
  }
  for (std::size_t s = 0; s < segment_count(); ++s) {
    for (std::size_t t = s + 1; t < segment_count(); ++t) {
      const Segment a = segment(s), b = segment(t);
      if (adjacent(*this, s, t)) {
        // Sharing a vertex is allowed; folding back along each other is not.
        const Vec<2> da = a.direction(), db = b.direction();
        if (std::abs(cross(da, db)) <= 1e-12 * da.norm() * db.norm() && da.dot(db) < 0.0) {
          reject(*this, "segments " + std::to_string(s) + " and " + std::to_string(t)
                            + " fold back onto each other");
        }
        continue;
      }
      if (segments_intersect(a, b)) {
        reject(*this, "segments " + std::to_string(s) + " and " + std::to_string(t)
                          + " cross or touch (the outline must not intersect itself)");
      }
    }
  }
}

CornerKind Body::corner(std::size_t k) const {
  if (!closed && (k == 0 || k + 1 == points.size())) return CornerKind::end;
  const std::size_t n = points.size();
  const Vec<2> in = points[k] - points[(k + n - 1) % n];
  const Vec<2> out = points[(k + 1) % n] - points[k];
  const double z = cross(in, out);
  if (std::abs(z) <= 1e-12 * in.norm() * out.norm()) return CornerKind::flat;
  return z > 0.0 ? CornerKind::convex : CornerKind::concave;  // left turn: towards the body
}

double Body::fluid_angle(std::size_t k) const {
  if (corner(k) == CornerKind::end) return 0.0;
  const std::size_t n = points.size();
  const Vec<2> in = points[k] - points[(k + n - 1) % n];
  const Vec<2> out = points[(k + 1) % n] - points[k];
  const double turn = std::atan2(cross(in, out), in.dot(out));  // > 0: left, towards the body
  return std::acos(-1.0) + turn;
}

BodyLocation locate(const Body& body, const Vec<2>& p) {
  return BodyOutline(body).locate(p);
}

BodyOutline::BodyOutline(const Body& body) : body_(body) {
  const std::size_t n_segments = body.segment_count();
  const std::size_t n_points = body.points.size();
  for (std::size_t s = 0; s < n_segments; ++s) {
    const Segment seg = body.segment(s);
    start_.push_back(seg.a);
    end_.push_back(seg.b);
    direction_.push_back(seg.direction());
    length2_.push_back(seg.direction().squaredNorm());
    normal_.push_back(seg.right_normal());
  }
  for (std::size_t s = 0; s < n_segments; ++s) {
    const bool start_vertex = body.closed || s > 0;
    const bool end_vertex = body.closed || s + 2 < n_points;
    start_vertex_.push_back(start_vertex ? 1 : 0);
    end_vertex_.push_back(end_vertex ? 1 : 0);
    start_normal_.push_back(start_vertex
                                ? Vec<2>(normal_[s] + normal_[(s + n_segments - 1) % n_segments])
                                : normal_[s]);
    end_normal_.push_back(end_vertex ? Vec<2>(normal_[s] + normal_[(s + 1) % n_segments])
                                     : normal_[s]);
  }
}

BodyLocation BodyOutline::locate(const Vec<2>& p) const {
  BodyLocation where;
  // Squared distances in the loop, one square root at the end: norm() is sqrt(squaredNorm()).
  double best = std::numeric_limits<double>::infinity();
  double parameter = 0.0;
  const std::size_t n_segments = start_.size();
  for (std::size_t s = 0; s < n_segments; ++s) {
    const double t = std::clamp((p - start_[s]).dot(direction_[s]) / length2_[s], 0.0, 1.0);
    const double d2 = (p - (start_[s] + t * direction_[s])).squaredNorm();
    if (d2 < best) {
      best = d2;
      where.segment = s;
      parameter = t;
    }
  }
  where.distance = std::sqrt(best);
  const std::size_t s = where.segment;
  Vec<2> normal = normal_[s];
  Vec<2> nearest = start_[s] + parameter * direction_[s];
  if (parameter == 0.0 && start_vertex_[s] != 0) {
    normal = start_normal_[s];
    nearest = start_[s];
  } else if (parameter == 1.0 && end_vertex_[s] != 0) {
    normal = end_normal_[s];
    nearest = end_[s];
  }
  where.inside = (p - nearest).dot(normal) < 0.0;
  return where;
}

}  // namespace shockbench::solver
