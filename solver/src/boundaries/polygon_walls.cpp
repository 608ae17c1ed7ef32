#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/polygon_walls.hpp>
#include <shockbench/solver/core/parameter_check.hpp>

namespace shockbench::solver {
namespace {

WallMirror reflection(const Body& body, std::size_t b, std::size_t s) {
  const Segment seg = body.segment(s);
  const Vec<2> n = seg.right_normal();
  WallMirror m;
  m.linear = {1.0 - 2.0 * n[0] * n[0], -2.0 * n[0] * n[1], -2.0 * n[1] * n[0],
              1.0 - 2.0 * n[1] * n[1]};  // I - 2 n n^T
  m.offset = 2.0 * seg.a.dot(n) * n;     // x - 2 ((x - a) . n) n
  m.body = b;
  m.segment = s;
  return m;
}

// first, then second.
WallMirror compose(const WallMirror& first, const WallMirror& second) {
  const auto& a = second.linear;
  const auto& b = first.linear;
  WallMirror m;
  m.linear = {a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2],
              a[2] * b[1] + a[3] * b[3]};
  m.offset = second.map_vector(first.offset) + second.offset;
  m.body = first.body;
  m.segment = first.segment;
  m.second_segment = second.segment;
  return m;
}

struct Bounds {
  Vec<2> lo, hi;
  bool contains(const Vec<2>& x, double margin) const {
    return x[0] > lo[0] - margin && x[0] < hi[0] + margin && x[1] > lo[1] - margin
           && x[1] < hi[1] + margin;
  }
};

Bounds bounds_of(const Body& body) {
  Bounds b{body.points[0], body.points[0]};
  for (const auto& p : body.points) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

// Rule (2) of polygon_walls.hpp: is s the nearest segment of the body to g (ties to the lowest
// index)?
bool owned_by(const Body& body, std::size_t s, const Vec<2>& g, double tie) {
  const double own = body.segment(s).distance(g);
  for (std::size_t t = 0; t < body.segment_count(); ++t) {
    if (t == s) continue;
    const double other = body.segment(t).distance(g);
    if (other < own - tie || (t < s && other <= own + tie)) return false;
  }
  return true;
}

// The foot of the perpendicular from x falls on the segment (not beyond an end).
bool faces(const Segment& s, const Vec<2>& x) {
  const Vec<2> d = s.direction();
  const double t = (x - s.a).dot(d) / d.squaredNorm();
  return t >= 0.0 && t <= 1.0;
}

std::string name_of(const Body& body) {
  return body.name.empty() ? "unnamed" : body.name;
}

}  // namespace

std::size_t PolygonWallGhosts::make(ParticleSet<2>& particles, std::size_t n_parents,
                                    std::span<const Body> bodies, double reach) {
  require_parameter(reach > 0.0 && std::isfinite(reach), "polygon wall ghost reach",
                    "finite and > 0", reach);
  if (n_parents > particles.size()) {
    throw std::invalid_argument("polygon wall ghosts: n_parents exceeds the particle count");
  }
  for (const Body& body : bodies) body.validate();
  const double tie = 1e-9 * reach;

  // Mirror maps: per body, one per segment, then two per concave corner.
  mirrors_.clear();
  std::vector<std::size_t> first_mirror(bodies.size());
  std::vector<Bounds> box(bodies.size());
  const std::vector<BodyOutline> outlines(bodies.begin(), bodies.end());
  std::size_t most_segments = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    first_mirror[b] = mirrors_.size();
    box[b] = bounds_of(body);
    most_segments = std::max(most_segments, body.segment_count());
    for (std::size_t s = 0; s < body.segment_count(); ++s)
      mirrors_.push_back(reflection(body, b, s));
    for (std::size_t k = 0; k < body.points.size(); ++k) {
      if (body.corner(k) != CornerKind::concave) continue;
      const std::size_t before = (k + body.segment_count() - 1) % body.segment_count();
      const WallMirror& ra = mirrors_[first_mirror[b] + before];
      const WallMirror& rb = mirrors_[first_mirror[b] + k];
      const WallMirror ab = compose(ra, rb), ba = compose(rb, ra);
      mirrors_.push_back(ab);
      mirrors_.push_back(ba);
    }
  }
  near_.resize(most_segments);

  parent_.clear();
  mirror_of_.clear();
  ordinal_.clear();
  auto add = [&](std::size_t parent, std::size_t mirror, std::size_t& count) {
    parent_.push_back(parent);
    mirror_of_.push_back(static_cast<std::uint32_t>(mirror));
    ordinal_.push_back(static_cast<std::uint8_t>(count++));
  };
  for (std::size_t i = 0; i < n_parents; ++i) {
    const Vec<2> x = particles.x[i];
    std::size_t count = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Body& body = bodies[b];
      if (!box[b].contains(x, reach)) continue;
      bool any = false;
      for (std::size_t s = 0; s < body.segment_count(); ++s) {
        near_[s] = body.segment(s).distance(x) < reach ? 1 : 0;
        any = any || near_[s] != 0;
      }
      if (!any) continue;
      if (outlines[b].locate(x).inside) {
        throw std::invalid_argument("polygon wall ghosts: particle id "
                                    + std::to_string(particles.id[i]) + " lies inside body '"
                                    + name_of(body) + "' (call reflect_out_of_bodies first)");
      }
      for (std::size_t s = 0; s < body.segment_count(); ++s) {
        if (near_[s] == 0) continue;
        const std::size_t m = first_mirror[b] + s;
        const Vec<2> g = mirrors_[m].apply(x);
        const BodyLocation where = outlines[b].locate(g);
        if (where.inside && where.distance > tie && owned_by(body, s, g, tie)) add(i, m, count);
      }
      std::size_t m = first_mirror[b] + body.segment_count();
      for (std::size_t k = 0; k < body.points.size(); ++k) {
        if (body.corner(k) != CornerKind::concave) continue;
        const std::size_t before = (k + body.segment_count() - 1) % body.segment_count();
        // Only particles facing both walls (feet on both segments): at an obtuse corner the
        // others would put a double image where a single one already is.
        if (near_[before] != 0 && near_[k] != 0 && faces(body.segment(before), x)
            && faces(body.segment(k), x)) {
          const Vec<2> g1 = mirrors_[m].apply(x), g2 = mirrors_[m + 1].apply(x);
          const BodyLocation w1 = outlines[b].locate(g1), w2 = outlines[b].locate(g2);
          if (w1.inside && w1.distance > tie) add(i, m, count);
          if ((g2 - g1).norm() > tie && w2.inside && w2.distance > tie) add(i, m + 1, count);
        }
        m += 2;
      }
    }
  }
  offset_ = particles.size();
  particles.resize(offset_ + parent_.size());
  update(particles);
  return parent_.size();
}

void PolygonWallGhosts::update(ParticleSet<2>& particles) const {
  const std::size_t n = parent_.size();
  if (particles.size() < offset_ + n) {
    throw std::logic_error("polygon wall ghosts: the ghost block is no longer in the particle set");
  }
  particles.for_each_field([&](auto& field) {
    for (std::size_t g = 0; g < n; ++g) field[offset_ + g] = field[parent_[g]];
  });
  for (std::size_t g = 0; g < n; ++g) {
    const std::size_t i = offset_ + g;
    const WallMirror& m = mirrors_[mirror_of_[g]];
    particles.x[i] = m.apply(particles.x[i]);
    particles.v[i] = m.map_vector(particles.v[i]);
    particles.a[i] = m.map_vector(particles.a[i]);
    particles.id[i] = polygon_ghost_id(particles.id[parent_[g]], ordinal_[g]);
  }
}

std::size_t reflect_out_of_bodies(ParticleSet<2>& particles, std::size_t n_real,
                                  std::span<const Body> bodies) {
  const std::vector<BodyOutline> outlines(bodies.begin(), bodies.end());
  return reflect_out_of_bodies(particles, n_real, std::span<const BodyOutline>(outlines));
}

std::size_t reflect_out_of_bodies(ParticleSet<2>& particles, std::size_t n_real,
                                  std::span<const BodyOutline> outlines) {
  constexpr int kMaxReflections = 4;
  std::size_t reflections = 0;
  for (const BodyOutline& outline : outlines) {
    const Body& body = outline.body();
    const Bounds box = bounds_of(body);
    for (std::size_t i = 0; i < n_real; ++i) {
      // An open polyline's body extends beyond its points: no shortcut for it.
      if (body.closed && !box.contains(particles.x[i], 0.0)) continue;
      BodyLocation where = outline.locate(particles.x[i]);
      int count = 0;
      while (where.inside) {
        if (count == kMaxReflections) {
          throw std::runtime_error("particle id " + std::to_string(particles.id[i])
                                   + " is still inside body '" + name_of(body) + "' after "
                                   + std::to_string(kMaxReflections) + " reflections");
        }
        const Segment wall = body.segment(where.segment);
        particles.x[i] = wall.mirror(particles.x[i]);
        particles.v[i] = reflect_vector(particles.v[i], wall.right_normal());
        ++count;
        where = outline.locate(particles.x[i]);
      }
      reflections += static_cast<std::size_t>(count);
    }
  }
  return reflections;
}

}  // namespace shockbench::solver
