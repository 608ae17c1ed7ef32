// The check that "a uniform flow parallel to each wall of a polygon stays uniform", done
// without a time integrator: for a uniform state on a cubic lattice cut by the walls, with the
// polygon-wall ghosts,
//   (a) the summation density of every fluid particle near a wall equals the interior one, and
//   (b) the SPH pressure-gradient acceleration of the uniform pressure has no component normal
//       to the wall,
// exactly where the images continue the lattice (walls halfway between rows, corners of the
// step), and within the measured bounds stated below where they cannot (inclined walls, walls
// off the rows). A uniform flow parallel to a wall only moves the lattice along the wall, so
// these static sums are what its density and normal acceleration would be at every step.
//
// Units: density error relative to the interior summation density; acceleration in units of
// P / (rho h). Particles are classed by the nearest wall feature within the kernel reach 2h:
// concave corner, convex corner (a vertex within reach), else a flat (axis-aligned) or inclined
// wall. Only particles farther than the reach from the lattice's own outer edges are measured.
// Resolution 40 particles per unit length, h = 1.2 Delta.

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "support/sph_sums.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/polygon_walls.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

constexpr double kSpacing = 1.0 / 40;
constexpr double kH = CubicSpline::default_eta * kSpacing;
constexpr double kReach = CubicSpline::support * kH;
constexpr double kDeg = std::numbers::pi / 180.0;

enum WallClass { flat, inclined, concave, convex, classes };
constexpr std::array<const char*, classes> kClassName{"flat wall", "inclined wall",
                                                      "concave corner", "convex corner"};

struct Worst {
  double density = 0.0;  // max |rho / rho_interior - 1|
  double normal = 0.0;   // max |a . n| rho h / P
  std::size_t count = 0;
  Vec<2> where = Vec<2>::Zero();  // the particle with the worst density
};

struct Measurement {
  std::array<Worst, classes> with_ghosts;
  std::array<Worst, classes> without_ghosts;  // the same sums with no ghosts, for scale
  double interior_density = 0.0;
};

ParticleSet<2> fluid_lattice(const Vec<2>& lo, const Vec<2>& hi, std::span<const Body> bodies) {
  const auto lattice = make_lattice<2>(LatticeType::cubic, lo, hi, kSpacing);
  ParticleSet<2> p;
  for (const auto& x : lattice.positions) {
    bool fluid = true;
    for (const Body& b : bodies) fluid = fluid && !inside(b, x);
    if (!fluid) continue;
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.m[i] = kSpacing * kSpacing;  // rho = 1
    p.h[i] = kH;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

double interior_density() {
  ParticleSet<2> p = fluid_lattice(Vec<2>(0, 0), Vec<2>(0.5, 0.5), {});
  const Box<2> periodic{Vec<2>(0, 0), Vec<2>(0.5, 0.5), {true, true}};
  return test::summation_density(p, periodic, 1)[0];
}

// Class of a fluid particle near the bodies, or `classes` if it is beyond reach of them all.
WallClass class_of(std::span<const Body> bodies, const Vec<2>& x, Vec<2>& normal) {
  WallClass c = classes;
  double nearest = kReach;
  for (const Body& b : bodies) {
    const BodyLocation where = locate(b, x);
    if (where.distance >= kReach) continue;
    for (std::size_t k = 0; k < b.points.size(); ++k) {
      if ((x - b.points[k]).norm() >= kReach) continue;
      if (b.corner(k) == CornerKind::concave) c = concave;
      if (b.corner(k) == CornerKind::convex && c != concave) c = convex;
    }
    if (where.distance < nearest) {
      nearest = where.distance;
      const Segment s = b.segment(where.segment);
      normal = s.right_normal();
      if (c != concave && c != convex) {
        const Vec<2> t = s.unit_tangent();
        c = (std::abs(t[0]) < 1e-12 || std::abs(t[1]) < 1e-12) ? flat : inclined;
      }
    }
  }
  return c;
}

std::array<Worst, classes> worst_errors(const ParticleSet<2>& p, std::size_t n,
                                        std::span<const Body> bodies, const Vec<2>& lo,
                                        const Vec<2>& hi, double rho_interior) {
  const Box<2> open{lo, hi, {false, false}};
  const auto rho = test::summation_density(p, open, n);
  const auto a = test::uniform_pressure_acceleration(p, open, n, 1.0, 1.0);
  std::array<Worst, classes> worst{};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& x = p.x[i];
    const bool away_from_edges = (x - lo).minCoeff() > kReach && (hi - x).minCoeff() > kReach;
    if (!away_from_edges) continue;
    Vec<2> normal = Vec<2>::Zero();
    const WallClass c = class_of(bodies, x, normal);
    if (c == classes) continue;
    Worst& w = worst[c];
    ++w.count;
    const double e = std::abs(rho[i] / rho_interior - 1.0);
    if (e > w.density) {
      w.density = e;
      w.where = x;
    }
    w.normal = std::max(w.normal, std::abs(a[i].dot(normal)) * kH);
  }
  return worst;
}

Measurement measure(const std::string& name, const std::vector<Body>& bodies, const Vec<2>& lo,
                    const Vec<2>& hi) {
  Measurement m;
  m.interior_density = interior_density();
  ParticleSet<2> p = fluid_lattice(lo, hi, bodies);
  const std::size_t n = p.size();
  m.without_ghosts = worst_errors(p, n, bodies, lo, hi, m.interior_density);
  PolygonWallGhosts walls;
  walls.make(p, n, bodies, kReach);
  m.with_ghosts = worst_errors(p, n, bodies, lo, hi, m.interior_density);
  for (int c = 0; c < classes; ++c) {
    const Worst& w = m.with_ghosts[c];
    if (w.count == 0) continue;
    std::printf(
        "[ measured ] %-22s %-15s n=%4zu  density error %.2e (at %.4f %.4f), "
        "|a_n| rho h/P %.2e; without ghosts %.2e, %.2e\n",
        name.c_str(), kClassName[c], w.count, w.density, w.where[0], w.where[1], w.normal,
        m.without_ghosts[c].density, m.without_ghosts[c].normal);
  }
  return m;
}

void expect_bounds(const Measurement& m, WallClass c, double density, double normal,
                   const char* what) {
  const Worst& w = m.with_ghosts[c];
  ASSERT_GT(w.count, 0u) << what << ": no particle near a " << kClassName[c];
  EXPECT_TRUE(close_abs(w.density, 0.0, density, std::string(what) + " density error"));
  EXPECT_TRUE(close_abs(w.normal, 0.0, normal, std::string(what) + " |a_n| rho h / P"));
}

Body floor_at(double y) {
  return Body{"floor", {Vec<2>(2, y), Vec<2>(-1, y)}, false};
}

// A straight wall through `point` at `theta` degrees to the x axis, body below it.
Body inclined_wall(const Vec<2>& point, double theta_deg) {
  const Vec<2> t(std::cos(theta_deg * kDeg), std::sin(theta_deg * kDeg));
  return Body{"incline", {point + 2.0 * t, point - 2.0 * t}, false};
}

// Floor at y0, ramp of theta from x0 to x1, flat top beyond: concave and convex corner.
Body wedge_with_top(double theta_deg, double x0, double x1, double y0) {
  const double top = y0 + (x1 - x0) * std::tan(theta_deg * kDeg);
  return Body{"wedge", {Vec<2>(2, top), Vec<2>(x1, top), Vec<2>(x0, y0), Vec<2>(-1, y0)}, false};
}

// Walls halfway between lattice rows: the images continue the lattice, both sums are exact
// (round-off), and without ghosts the same particles miss a fifth of their density and feel an
// outward push of about P / (rho h).
TEST(PolygonWallDensity, FlatWallBetweenRowsIsExact) {
  const auto m = measure("flat, between rows", {floor_at(0.25)}, Vec<2>(0, 0), Vec<2>(1, 0.6));
  expect_bounds(m, flat, 1e-12, 1e-10, "flat wall between rows");
  EXPECT_GT(m.without_ghosts[flat].density, 0.2);
  EXPECT_GT(m.without_ghosts[flat].normal, 1.0);
}

TEST(PolygonWallDensity, StepCornersOnTheLatticeAreExact) {
  const Body step{
      "step", {Vec<2>(2, 0.45), Vec<2>(0.5, 0.45), Vec<2>(0.5, 0.25), Vec<2>(-1, 0.25)}, false};
  const auto m = measure("step", {step}, Vec<2>(0, 0), Vec<2>(1, 0.9));
  expect_bounds(m, flat, 1e-12, 1e-10, "step walls");
  expect_bounds(m, concave, 1e-12, 1e-10, "step foot (concave 90 deg)");
  expect_bounds(m, convex, 1e-12, 1e-10, "step top (convex 270 deg)");
}

// An inclined wall with a lattice whose rows run parallel to it, halfway between rows: the
// images across the inclined line continue the lattice, so the sums are exact again. (The
// error of the cut lattices below is the cut's, not the mirror's.)
TEST(PolygonWallDensity, InclinedWallWithAlignedLatticeIsExact) {
  for (const double theta : {20.0, 30.0}) {
    const Vec<2> t(std::cos(theta * kDeg), std::sin(theta * kDeg)), n(-t[1], t[0]);
    const Vec<2> origin(0.5, 0.3);
    const auto rows =
        make_lattice<2>(LatticeType::cubic, Vec<2>(-0.5, 0), Vec<2>(0.5, 0.5), kSpacing);
    ParticleSet<2> p;
    for (const auto& q : rows.positions) {
      const std::size_t i = p.size();
      p.resize(i + 1);
      p.x[i] = origin + q[0] * t + q[1] * n;
      p.m[i] = kSpacing * kSpacing;
      p.h[i] = kH;
    }
    const std::size_t count = p.size();
    const std::vector<Body> bodies{inclined_wall(origin, theta)};
    PolygonWallGhosts walls;
    walls.make(p, count, bodies, kReach);
    const Box<2> open{Vec<2>(-9, -9), Vec<2>(9, 9), {false, false}};
    const auto rho = test::summation_density(p, open, count);
    const auto a = test::uniform_pressure_acceleration(p, open, count, 1.0, 1.0);
    const double rho_interior = interior_density();
    double worst_density = 0.0, worst_normal = 0.0;
    std::size_t measured = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const auto& q = rows.positions[i];  // rotated-frame position: skip the outer edges
      if (std::abs(q[0]) > 0.5 - kReach || q[1] > 0.5 - kReach || q[1] > kReach) continue;
      ++measured;
      worst_density = std::max(worst_density, std::abs(rho[i] / rho_interior - 1.0));
      worst_normal = std::max(worst_normal, std::abs(a[i].dot(n)) * kH);
    }
    EXPECT_GT(measured, 50u);
    EXPECT_TRUE(close_abs(worst_density, 0.0, 1e-12, "aligned inclined wall density error"));
    EXPECT_TRUE(close_abs(worst_normal, 0.0, 1e-10, "aligned inclined wall |a_n| rho h / P"));
  }
}

// A cubic lattice cut by walls it is not aligned with: particles at every distance from the
// wall, and those very close to it meet their own images (density up) while the next ones
// see a gap (density down). The bounds are engineering bounds on the measured values printed
// by the tests (measured worst case x ~1.5), not exact results; the ghosts still roughly halve
// the worst normal acceleration of no ghosts at all.
void expect_ghosts_reduce_normal_push(const Measurement& m, WallClass c, const char* what) {
  EXPECT_LT(m.with_ghosts[c].normal, m.without_ghosts[c].normal) << what;
}

TEST(PolygonWallDensity, FlatWallOffTheRows) {
  const auto m = measure("flat, quarter row off", {floor_at(0.25 + 0.25 * kSpacing)}, Vec<2>(0, 0),
                         Vec<2>(1, 0.6));
  expect_bounds(m, flat, 0.4, 0.6, "flat wall a quarter row off");  // measured 0.28, 0.39
  expect_ghosts_reduce_normal_push(m, flat, "flat wall off rows");
}

TEST(PolygonWallDensity, InclinedWallsCuttingTheLattice) {
  for (const double theta : {20.0, 30.0}) {
    const std::string name = "inclined " + std::to_string(int(theta)) + " deg";
    const auto m =
        measure(name, {inclined_wall(Vec<2>(0.3, 0.3), theta)}, Vec<2>(0, 0), Vec<2>(1, 1));
    // measured: 20 deg 0.28, 0.57; 30 deg 0.30, 0.50
    expect_bounds(m, inclined, 0.45, 0.85, name.c_str());
    expect_ghosts_reduce_normal_push(m, inclined, name.c_str());
  }
}

TEST(PolygonWallDensity, WedgeRampCornersCuttingTheLattice) {
  struct Bounds {
    double theta, concave_rho, concave_a, convex_rho, convex_a, ramp_rho, ramp_a;
  };
  // measured: 20 deg concave 0.13, 0.57; convex 0.13, 0.56; ramp 0.27, 0.40
  //           30 deg concave 0.15, 0.25; convex 0.12, 0.43; ramp 0.30, 0.50
  for (const Bounds& b : {Bounds{20.0, 0.2, 0.85, 0.2, 0.85, 0.45, 0.6},
                          Bounds{30.0, 0.25, 0.4, 0.2, 0.65, 0.45, 0.75}}) {
    const std::string name = "wedge " + std::to_string(int(b.theta)) + " deg";
    const auto m =
        measure(name, {wedge_with_top(b.theta, 0.4, 0.75, 0.25)}, Vec<2>(0, 0), Vec<2>(1.2, 1.0));
    expect_bounds(m, concave, b.concave_rho, b.concave_a, (name + " ramp start").c_str());
    expect_bounds(m, convex, b.convex_rho, b.convex_a, (name + " ramp top").c_str());
    expect_bounds(m, inclined, b.ramp_rho, b.ramp_a, (name + " ramp").c_str());
    for (const WallClass c : {concave, convex, inclined}) {
      expect_ghosts_reduce_normal_push(m, c, name.c_str());
    }
  }
}

TEST(PolygonWallDensity, DiamondWith45DegreeWalls) {
  Body d{"diamond", {Vec<2>(0.7, 0.5), Vec<2>(0.5, 0.7), Vec<2>(0.3, 0.5), Vec<2>(0.5, 0.3)}, true};
  for (auto& x : d.points) x[0] += 0.25 * kSpacing;  // no lattice point on a wall
  const auto m = measure("diamond 45 deg", {d}, Vec<2>(0, 0), Vec<2>(1, 1));
  expect_bounds(m, inclined, 0.3, 0.65, "diamond walls");  // measured 0.20, 0.42
  expect_bounds(m, convex, 0.65, 1.4, "diamond corners");  // measured 0.43, 0.94
  expect_ghosts_reduce_normal_push(m, inclined, "diamond walls");
  expect_ghosts_reduce_normal_push(m, convex, "diamond corners");
}

}  // namespace
}  // namespace shockbench::solver
