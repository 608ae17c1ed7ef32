#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>
#include <vector>

#include "support/sph_sums.hpp"
#include "support/worst_error.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/inflow.hpp>
#include <shockbench/solver/boundaries/outflow.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;
using test::summation_density;
using test::WorstRelativeError;

template <int Dim>
ParticleSet<Dim> lattice_particles(const Lattice<Dim>& lattice, double rho, double h,
                                   const Vec<Dim>& v) {
  ParticleSet<Dim> p;
  p.resize(lattice.positions.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = lattice.positions[i];
    p.v[i] = v;
    p.m[i] = rho * lattice.geometry.cell_volume;
    p.rho[i] = rho;
    p.u[i] = 1.0 + 0.001 * double(i);
    p.h[i] = h;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

// Summation density of an interior particle of the infinite lattice (a periodic box).
double interior_density(const Lattice<2>& lattice, double rho, double h) {
  Box<2> periodic{lattice.geometry.lo, lattice.geometry.hi, {true, true}};
  const auto p = lattice_particles<2>(lattice, rho, h, Vec<2>::Zero());
  return summation_density(p, periodic, 1)[0];
}

// Uniform flow through a channel (periodic across): supersonic inflow buffer on the left,
// outflow on the right. Every real particle, those in the margin beyond the outflow face too,
// keeps the interior summation density (to round-off: the shifted layer continues the lattice),
// at every lattice phase; mass is conserved with the boundary fluxes counted; the particle
// count is the lattice's.
//
// The initial lattice fills the margin too, up to the deletion plane, and the margin is a whole
// number of rows (3 rows = 0.15 >= 2h = 0.12): a lattice that stopped short of the plane would
// leave a gap behind its last row until the rows reach the plane.
TEST(OutflowBoundary, UniformFlowThroughTheDomainKeepsTheExitDensity) {
  const double spacing = 1.0 / 20, rho = 1.4, V = 2.0;
  const double h = CubicSpline::default_eta * spacing;
  const double reach = CubicSpline::support * h;
  const double margin = 3 * spacing;
  const auto lattice =
      make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1 + margin, 0.5), spacing);
  InflowSpec<2> in;
  in.lattice = lattice.geometry;
  in.state = InflowState{rho, 1.0 / (0.4 * rho), 1.0, 1.0, V, 1.0};
  in.depth = reach;
  in.first_id = static_cast<std::int64_t>(lattice.positions.size());
  InflowBuffer<2> buffer(in);
  OutflowBoundary<2> outflow(OutflowSpec<2>{0, 1, 1.0, margin, spacing});
  EXPECT_TRUE(close_abs(outflow.layer(reach), 3 * spacing, 1e-15, "layer = 3 rows >= 2h"));

  auto p = lattice_particles(lattice, rho, h, Vec<2>(V, 0));
  std::size_t n_real = p.size();
  const Box<2> channel{Vec<2>(-10, 0), Vec<2>(10, 0.5), {false, true}};
  const double rho_interior = interior_density(lattice, rho, h);
  double mass0 = 0.0;
  for (std::size_t i = 0; i < n_real; ++i) mass0 += p.m[i];
  double mass_in = 0.0, mass_out = 0.0;
  std::size_t removed = 0;
  WorstRelativeError worst;
  std::int64_t worst_id = -1;
  Vec<2> worst_x = Vec<2>::Zero();
  const double dt = 0.0037;  // incommensurate with the spacing: every phase is visited
  for (int step = 1; step <= 200; ++step) {
    for (std::size_t i = 0; i < n_real; ++i) p.x[i] += dt * p.v[i];
    buffer.advance(dt);
    const auto out = outflow.remove(p, n_real);
    n_real -= out.particles;
    removed += out.particles;
    mass_out += out.totals.mass;
    const auto flux_in = buffer.refill(p, n_real);
    n_real += flux_in.particles;
    mass_in += flux_in.totals.mass;
    buffer.append(p);
    outflow.make_ghosts(p, n_real, reach);
    ASSERT_EQ(p.size(), n_real + buffer.size() + outflow.size());
    double mass = 0.0;
    for (std::size_t i = 0; i < n_real; ++i) mass += p.m[i];
    ASSERT_TRUE(close_rel(mass, mass0 + mass_in - mass_out, 1e-13, "M = M0 + in - out"));
    if (step % 10 != 0) continue;
    const auto density = summation_density(p, channel, n_real);
    for (std::size_t i = 0; i < n_real; ++i) {
      const double before = worst.error;
      worst.add(density[i], rho_interior, i);
      if (worst.error > before) {
        worst_id = p.id[i];
        worst_x = p.x[i];
      }
    }
  }
  EXPECT_TRUE(close_rel(worst.value, worst.reference, 1e-12, "worst density, all reals"))
      << "particle id " << worst_id << " at " << worst_x.transpose();
  // Reals: exactly the lattice rows between the inflow face and the deletion plane.
  const double t = buffer.time();
  std::size_t rows_present = 0, rows_removed = 0;
  for (std::int64_t k = -buffer.rows_joined(); k < 23; ++k) {
    const double x = 0.5 * spacing + double(k) * spacing + V * t;
    rows_present += (x >= 0.0 && x <= outflow.exit_plane()) ? 1 : 0;
    rows_removed += x > outflow.exit_plane() ? 1 : 0;
  }
  EXPECT_EQ(n_real, rows_present * 10);
  EXPECT_EQ(removed, rows_removed * 10);
  EXPECT_GT(removed, 230u);  // more than the initial content left through the exit
}

TEST(OutflowBoundary, ShiftedLayerIsExactWhereTheLastRowMeetsThePlane) {
  // The phase where a mirror image would meet its own particle: the last row (x = 0.975) sits
  // 1e-3 spacing before the plane. The solver's shifted layer continues the lattice there.
  const double spacing = 1.0 / 20, rho = 1.0;
  const double h = CubicSpline::default_eta * spacing;
  const double reach = CubicSpline::support * h;
  const auto lattice = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 0.5), spacing);
  const Box<2> channel{Vec<2>(-10, 0), Vec<2>(10, 0.5), {false, true}};
  const double rho_interior = interior_density(lattice, rho, h);
  const double exit = 0.975 + 1e-3 * spacing;
  OutflowBoundary<2> outflow(OutflowSpec<2>{0, 1, exit, 0.0, spacing});
  auto shifted = lattice_particles<2>(lattice, rho, h, Vec<2>::Zero());
  const std::size_t n = shifted.size();
  outflow.make_ghosts(shifted, n, reach);
  const auto density = summation_density(shifted, channel, n);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (shifted.x[i][0] < reach) continue;  // the channel's open upstream end has no layer
    ++checked;
    ASSERT_TRUE(close_rel(density[i], rho_interior, 1e-12, "density with the shifted layer"))
        << "particle " << i << " at x = " << shifted.x[i][0];
  }
  EXPECT_GT(checked, n / 2);
}

// A stream whose rows are closer than the exit's row spacing (a post-shock region: compressed
// by 1/0.7 along the flow). The copies, shifted by L = 3 rows of the initial lattice, land at a
// fixed offset from the stream's own rows, since L is no multiple of the compressed period: the
// margin particles at the plane see a permanent seam, and their density is off by percents.
// That seam is what piled the wedge's flow up at a subsonic exit (theta = 30 deg). Departed
// particles are the stream itself moving on: no seam, the interior density to round-off.
TEST(OutflowBoundary, DepartedParticlesContinueACompressedStreamWhereCopiesLeaveASeam) {
  const double spacing = 1.0 / 20, squeeze = 0.7, rho = 1.4, V = 2.0;
  const double h = CubicSpline::default_eta * spacing;
  const double reach = CubicSpline::support * h;
  const double margin = 3 * spacing;
  const double exit = 1.0 + margin;
  // The stream: a lattice from x = -2 to the plane, x squeezed by 0.7 (rows 0.035 apart).
  const auto lattice =
      make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(3.0 / squeeze, 0.5), spacing);
  auto stream = lattice_particles(lattice, rho / squeeze, h, Vec<2>(V, 0));
  for (std::size_t i = 0; i < stream.size(); ++i) stream.x[i][0] = squeeze * stream.x[i][0] - 2.0;
  stream.m.assign(stream.size(), rho * squeeze * lattice.geometry.cell_volume);
  for (auto& c : stream.cs) c = 1.0;
  // Its interior density: the same squeezed lattice in a periodic box.
  ParticleSet<2> cell = stream;
  const Box<2> period{Vec<2>(-2.0, 0), Vec<2>(1.0, 0.5), {true, true}};
  const double rho_interior = summation_density(cell, period, 1)[0];

  const Box<2> channel{Vec<2>(-10, 0), Vec<2>(10, 0.5), {false, true}};
  double worst[2] = {0.0, 0.0};
  for (int departures = 0; departures < 2; ++departures) {
    OutflowSpec<2> spec{0, 1, 1.0, margin, spacing};
    spec.departure_mach = departures ? 0.1 : -1.0;
    OutflowBoundary<2> outflow(spec);
    auto p = stream;
    std::size_t n_real = p.size();
    const double dt = 0.0037;  // incommensurate with the rows: every phase is visited
    double t = 0.0;
    for (int step = 1; step <= 120; ++step) {
      for (std::size_t i = 0; i < n_real; ++i) p.x[i] += dt * p.v[i];
      t += dt;
      outflow.set_time(t);
      n_real -= outflow.remove(p, n_real).particles;
      outflow.make_ghosts(p, n_real, reach);
      // After the departed layer has filled (L / V = 0.075), over the last 0.3 of the domain.
      if (step < 40 || step % 10 != 0) continue;
      const auto density = summation_density(p, channel, n_real);
      for (std::size_t i = 0; i < n_real; ++i) {
        if (p.x[i][0] < 0.7) continue;
        worst[departures] = std::max(worst[departures], std::abs(density[i] / rho_interior - 1));
      }
      if (departures) {
        ASSERT_GT(outflow.departed(), 0u);
      }
    }
    ASSERT_LT(std::abs(p.x[0][0] - (-2.0 + V * t)), exit);  // the stream's tail is still in
  }
  std::printf("worst |rho / rho_interior - 1| at the exit: copies %.3g, departed %.3g\n", worst[0],
              worst[1]);
  RecordProperty("copies_seam_density_error", std::to_string(worst[0]));
  RecordProperty("departed_density_error", std::to_string(worst[1]));
  EXPECT_GT(worst[0], 0.01) << "the copies' seam";
  EXPECT_TRUE(close_abs(worst[1], 0.0, 1e-10, "departed: the stream continues"));
}

// A departure slower than sound through the face takes the far field's pressure on its own
// isentrope (p rho^-gamma kept), at the same mass flux (v_n rho kept); a supersonic departure
// keeps every field. Both move on along their (new) velocity, x(t) = x_departure + v (t - t_d).
TEST(OutflowBoundary, SubsonicDepartureTakesTheFarPressureOnItsIsentrope) {
  const double gamma = 1.4, rho0 = 2.0, p0 = 3.0, p_far = 4.5;
  const double cs0 = std::sqrt(gamma * p0 / rho0);
  OutflowSpec<2> spec{1, 1, 1.0, 0.0, 0.0};
  spec.departure_mach = 0.1;
  spec.far_pressure = [&](const Vec<2>& x) { return x[0] < 0.5 ? p_far : 100.0; };
  OutflowBoundary<2> outflow(spec);
  ParticleSet<2> p;
  p.resize(3);
  const double vn[3] = {0.5 * cs0, 2.0 * cs0, 0.5 * cs0};
  for (std::size_t i = 0; i < 3; ++i) {
    p.x[i] = Vec<2>(0.1 + 0.2 * double(i), 1.0 + 1e-3);  // beyond the plane (y = 1)
    p.v[i] = Vec<2>(0.3, vn[i]);
    p.m[i] = 0.01;
    p.rho[i] = rho0;
    p.p[i] = p0;
    p.u[i] = p0 / ((gamma - 1) * rho0);
    p.cs[i] = cs0;
    p.h[i] = 0.05;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  const double t0 = 0.25, t1 = 0.26;
  outflow.set_time(t0);
  ASSERT_EQ(outflow.remove(p, 3).particles, 3u);
  outflow.set_time(t1);
  ASSERT_EQ(outflow.make_ghosts(p, 0, 0.2), 3u);
  ASSERT_EQ(p.size(), 3u);
  const double rho1 = rho0 * std::pow(p_far / p0, 1 / gamma);
  // Subsonic, at x = 0.1: the far pressure.
  EXPECT_TRUE(close_rel(p.p[0], p_far, 1e-15, "p"));
  EXPECT_TRUE(close_rel(p.rho[0], rho1, 1e-14, "rho on the isentrope"));
  EXPECT_TRUE(close_rel(p.p[0] / std::pow(p.rho[0], gamma), p0 / std::pow(rho0, gamma), 1e-14,
                        "entropy function"));
  EXPECT_TRUE(close_rel(p.u[0], p_far / ((gamma - 1) * rho1), 1e-14, "u"));
  EXPECT_TRUE(close_rel(p.cs[0], std::sqrt(gamma * p_far / rho1), 1e-14, "cs"));
  EXPECT_TRUE(close_rel(p.rho[0] * p.v[0][1], rho0 * vn[0], 1e-14, "mass flux"));
  EXPECT_EQ(p.v[0][0], 0.3);
  EXPECT_TRUE(close_abs((p.x[0] - Vec<2>(0.1, 1.001) - (t1 - t0) * p.v[0]).norm(), 0.0, 1e-15,
                        "x at the clock"));
  EXPECT_EQ(p.id[0], outflow_ghost_id(0));
  // Supersonic: unchanged.
  EXPECT_EQ(p.p[1], p0);
  EXPECT_EQ(p.rho[1], rho0);
  EXPECT_EQ(p.v[1][1], vn[1]);
  // Subsonic at x = 0.5: the far field's other value there.
  EXPECT_TRUE(close_rel(p.p[2], 100.0, 1e-15, "p at x = 0.5"));
  // A far pressure that is not positive throws, naming the field.
  OutflowSpec<2> bad = spec;
  bad.far_pressure = [](const Vec<2>&) { return -1.0; };
  OutflowBoundary<2> broken(bad);
  ParticleSet<2> q = p;
  q.id[0] = 7;
  q.resize(1);
  EXPECT_THROW(broken.remove(q, 1), std::invalid_argument);
}

// Scattered particles: exactly those beyond the plane go, the rest keep their order and every
// field, the totals are the sums over the removed ones, and the storage is not reallocated.
TEST(OutflowBoundary, RemovesExactlyTheParticlesBeyondWithTheirTotals) {
  ParticleSet<3> p;
  const std::size_t n = 500;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = std::fmod(0.5 + 0.7548776662466927 * double(i + 1), 1.0);
    p.x[i] = Vec<3>(0.1 * double(i % 7), 0.2, 2.0 * f - 1.0);  // axis 2 in [-1, 1]
    p.v[i] = Vec<3>(0.1, -0.2, -1.0 - f);
    p.m[i] = 1.0 + 0.01 * double(i % 13);
    p.u[i] = 2.0 + f;
    p.rho[i] = 3.0 + double(i);
    p.id[i] = static_cast<std::int64_t>(10 * i);
  }
  p.resize(n + 40);  // a tail (buffer, ghosts) that remove() drops
  const auto before = p;
  // Lower face at z = -0.5, margin 0.25: particles with z < -0.75 leave.
  OutflowBoundary<3> outflow(OutflowSpec<3>{2, 0, -0.5, 0.25, 0.0});
  EXPECT_EQ(outflow.exit_plane(), -0.75);
  const auto* data = p.x.data();
  const auto capacity = p.rho.capacity();
  const auto flux = outflow.remove(p, n);
  EXPECT_EQ(p.x.data(), data);
  EXPECT_EQ(p.rho.capacity(), capacity);
  std::size_t expected_removed = 0;
  double mass = 0.0, kinetic = 0.0, thermal = 0.0;
  Vec<3> momentum = Vec<3>::Zero();
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (before.x[i][2] < -0.75) {
      ++expected_removed;
      mass += before.m[i];
      momentum += before.m[i] * before.v[i];
      kinetic += 0.5 * before.m[i] * before.v[i].squaredNorm();
      thermal += before.m[i] * before.u[i];
    } else {
      kept.push_back(i);
    }
  }
  ASSERT_GT(expected_removed, 50u);
  EXPECT_EQ(flux.particles, expected_removed);
  ASSERT_EQ(p.size(), kept.size());
  EXPECT_EQ(flux.totals.mass, mass);
  // Equal sums, but the library may contract m * v + sum into one rounding (FMA).
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(close_rel(flux.totals.momentum[k], momentum[k], 1e-14, "removed momentum"));
  }
  EXPECT_TRUE(close_rel(flux.totals.kinetic, kinetic, 1e-14, "removed kinetic energy"));
  EXPECT_TRUE(close_rel(flux.totals.thermal, thermal, 1e-14, "removed thermal energy"));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    ASSERT_EQ(p.id[k], before.id[kept[k]]);
    ASSERT_EQ(p.rho[k], before.rho[kept[k]]);
    ASSERT_EQ(p.x[k], before.x[kept[k]]);
  }
  EXPECT_EQ(outflow.remove(p, p.size()).particles, 0u);  // idempotent
}

TEST(OutflowBoundary, GhostsCopyTheLastLayerAndFollowTheirParents) {
  ParticleSet<2> p;
  p.resize(6);
  const double xs[6] = {0.1, 0.75, 0.79, 0.95, 1.0, 0.5};
  for (std::size_t i = 0; i < 6; ++i) {
    p.x[i] = Vec<2>(xs[i], 0.1 * double(i));
    p.v[i] = Vec<2>(1.0, 0.5);
    p.id[i] = static_cast<std::int64_t>(i);
    p.rho[i] = 1.0 + double(i);
  }
  p.resize(7);  // one buffer particle after the reals: the ghosts go after it
  p.x[6] = Vec<2>(-0.1, 0.0);
  OutflowBoundary<2> outflow(OutflowSpec<2>{0, 1, 1.0, 0.0, 0.0});
  ASSERT_EQ(outflow.make_ghosts(p, 6, 0.25), 3u);  // x in (0.75, 1]
  EXPECT_EQ(outflow.offset(), 7u);
  EXPECT_EQ(std::vector<std::size_t>(outflow.parents().begin(), outflow.parents().end()),
            (std::vector<std::size_t>{2, 3, 4}));
  for (std::size_t g = 0; g < 3; ++g) {
    const std::size_t i = 7 + g, j = outflow.parents()[g];
    EXPECT_TRUE(close_abs(p.x[i][0], p.x[j][0] + 0.25, 1e-15, "shifted x"));
    EXPECT_EQ(p.x[i][1], p.x[j][1]);
    EXPECT_EQ(p.v[i], p.v[j]);  // not reversed: zero gradient
    EXPECT_EQ(p.rho[i], p.rho[j]);
    EXPECT_EQ(p.id[i], outflow_ghost_id(p.id[j]));
    EXPECT_LT(p.id[i], 0);
  }
  p.x[3][0] = 1.01;  // parents move (a drift between rebuilds)
  p.rho[3] = 9.0;
  outflow.update(p);
  EXPECT_TRUE(close_abs(p.x[8][0], 1.26, 1e-15, "ghost follows its parent"));
  EXPECT_EQ(p.rho[8], 9.0);
  // 1.01 > exit: a particle that crossed during a step (removed at the next remove()) is no parent.
  EXPECT_EQ(outflow.make_ghosts(p, 6, 0.25), 2u);
  EXPECT_THROW(outflow.make_ghosts(p, 6, 0.0), std::invalid_argument);
  EXPECT_EQ(outflow.size(), 2u);  // a failed make_ghosts leaves the block as it was
  p.resize(9);
  EXPECT_THROW(outflow.update(p), std::logic_error);
  // Ids of outflow ghosts never collide with box-wall ghost ids of any parent.
  std::set<std::int64_t> ids;
  for (std::int64_t parent = 0; parent < 50; ++parent) {
    ids.insert(outflow_ghost_id(parent));
    for (int axis = 0; axis < 3; ++axis) {
      ids.insert(wall_ghost_id(parent, reflect_bit(axis, 0)));
      ids.insert(wall_ghost_id(parent, reflect_bit(axis, 1)));
    }
  }
  EXPECT_EQ(ids.size(), 50u * 7u);
}

// A wall crossing the exit at an angle, as the wedge's ramp crosses the top exit when it is steep:
// the fluid is a lattice above and left of the line through (0.25, 0) at 30 deg, the exit the
// top face y = 1. With the copies shifted normal to the face (up by L) the fluid along the wall
// beyond the exit is left empty, a strip L high: its points lie farther than a spacing from
// any particle. With the shift sloped like the wall (L / tan 30 along x, rounded to whole rows)
// every point of that strip has a particle within a spacing, and the tangential shift is a
// whole number of rows, so the lattice away from the wall still continues.
TEST(OutflowBoundary, SlopedShiftContinuesTheFluidAlongAnInclinedWall) {
  const double d = 0.02, theta = std::numbers::pi / 6, exit = 1.0, reach = 0.1;
  const double t = std::tan(theta);
  const auto lattice = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(2.5, exit), d);
  auto fluid_side = [&](const Vec<2>& x) { return x[1] > t * (x[0] - 0.25); };
  ParticleSet<2> fluid;
  for (const auto& x : lattice.positions) {
    if (!fluid_side(x)) continue;
    const std::size_t i = fluid.size();
    fluid.resize(i + 1);
    fluid.x[i] = x;
    fluid.id[i] = static_cast<std::int64_t>(i);
  }
  const std::size_t n = fluid.size();
  // Largest distance from a point of the fluid beyond the exit, within 2 d of the wall, to the
  // nearest particle or copy.
  const Vec<2> along(std::cos(theta), std::sin(theta)), normal(-std::sin(theta), std::cos(theta));
  auto largest_gap = [&](const ParticleSet<2>& p) {
    double worst = 0.0;
    for (double s = 0.0; s < 3.0; s += 0.25 * d) {
      for (double a = 0.5 * d; a < 2 * d; a += 0.25 * d) {
        const Vec<2> q = Vec<2>(0.25, 0.0) + s * along + a * normal;
        if (q[1] < exit + 0.25 * d || q[1] > exit + reach - 0.25 * d) continue;
        double nearest = INFINITY;
        for (std::size_t i = 0; i < p.size(); ++i) nearest = std::min(nearest, (p.x[i] - q).norm());
        worst = std::max(worst, nearest);
      }
    }
    return worst;
  };
  for (bool sloped : {false, true}) {
    OutflowSpec<2> spec{1, 1, exit, 0.0, d};
    if (sloped) spec.slope[0] = 1.0 / t;
    OutflowBoundary<2> outflow(spec);
    ParticleSet<2> p = fluid;
    outflow.make_ghosts(p, n, reach, fluid_side);
    const double gap = largest_gap(p);
    std::printf("%s shift: %zu copies, largest gap along the wall %.3g d\n",
                sloped ? "sloped" : "normal", outflow.size(), gap / d);
    if (!sloped) {
      EXPECT_GT(gap, 1.5 * d);  // the strip L = 0.1 high along the wall has no particle
    } else {
      EXPECT_LT(gap, 1.0 * d);
      const double L = outflow.layer(reach);
      const double tangential = d * std::round(L / t / d);  // 0.173 -> 9 rows
      for (std::size_t g = 0; g < outflow.size(); ++g) {
        const Vec<2>& x = p.x[outflow.offset() + g];
        const Vec<2>& parent = p.x[outflow.parents()[g]];
        ASSERT_TRUE(close_abs(x[1] - parent[1], L, 1e-12, "normal shift"));
        ASSERT_TRUE(close_abs(x[0] - parent[0], tangential, 1e-12, "tangential shift"));
      }
    }
  }
  OutflowSpec<2> bad{0, 1, exit, 0.0, d};
  bad.slope[1] = NAN;
  EXPECT_THROW(OutflowBoundary<2>{bad}, std::invalid_argument);
}

TEST(OutflowBoundary, LayerIsAWholeNumberOfRowsAndBadSpecsThrow) {
  OutflowBoundary<1> outflow(OutflowSpec<1>{0, 1, 0.0, 0.0, 0.1});
  EXPECT_TRUE(close_abs(outflow.layer(0.3), 0.3, 1e-15, "0.3 = 3 rows"));
  EXPECT_TRUE(close_abs(outflow.layer(0.31), 0.4, 1e-15, "0.31 -> 4 rows"));
  EXPECT_TRUE(close_abs(outflow.layer(0.01), 0.1, 1e-15, "at least one row"));
  EXPECT_THROW(OutflowBoundary<1>(OutflowSpec<1>{1, 1, 0.0, 0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(OutflowBoundary<1>(OutflowSpec<1>{0, 2, 0.0, 0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(OutflowBoundary<1>(OutflowSpec<1>{0, 1, 0.0, -0.1, 0.1}), std::invalid_argument);
  EXPECT_THROW(OutflowBoundary<1>(OutflowSpec<1>{0, 1, 0.0, 0.0, -0.1}), std::invalid_argument);
  ParticleSet<1> p;
  EXPECT_THROW(outflow.remove(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
