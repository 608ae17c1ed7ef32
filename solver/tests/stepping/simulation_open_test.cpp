// The driver with open faces and polygon bodies (boundary_spec.hpp): a uniform flow parallel to
// each wall of a polygon stays uniform and out of the body, and a uniform supersonic flow through
// an inflow/outflow channel stays uniform with a constant particle count, its balances of mass,
// momentum and energy closed by the boundary fluxes.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/boundaries/corner_fix.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

Scheme standard_scheme() {
  Scheme s;
  s.gamma = 1.4;
  s.viscosity = ViscosityForm::signal_velocity;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  s.conductivity = true;
  return s;
}

// Fills `lattice` with the uniform state (rho, p, v), skipping points inside any body.
ParticleSet<2> uniform_particles(const Lattice<2>& lattice, const std::vector<Body>& bodies,
                                 double rho, double p, const Vec<2>& v) {
  const double gamma = 1.4;
  ParticleSet<2> out;
  for (const auto& x : lattice.positions) {
    if (std::any_of(bodies.begin(), bodies.end(), [&](const Body& b) { return inside(b, x); })) {
      continue;
    }
    const std::size_t i = out.size();
    out.resize(i + 1);
    out.x[i] = x;
    out.v[i] = v;
    out.m[i] = rho * lattice.geometry.cell_volume;
    out.rho[i] = rho;
    out.u[i] = p / ((gamma - 1) * rho);
    out.p[i] = p;
    out.cs[i] = std::sqrt(gamma * p / rho);
    out.h[i] = CubicSpline::default_eta * lattice.geometry.mean_spacing();
    out.omega[i] = 1.0;
    out.alpha[i] = 1.0;
    out.id[i] = static_cast<std::int64_t>(i);
  }
  return out;
}

// Points of a cubic lattice of spacing d whose rows are parallel to the wall (a -> b) and whose
// first row lies d / 2 from it on the fluid side, inside [0, 1]^2.
Lattice<2> wall_aligned_lattice(const Segment& wall, double d) {
  Lattice<2> out;
  const Vec<2> t = wall.unit_tangent(), n = wall.right_normal();
  for (int i = 0; i < int(2 / d); ++i) {
    for (int j = -int(2 / d); j < int(2 / d); ++j) {
      const Vec<2> x = wall.a + (j + 0.5) * d * t + (i + 0.5) * d * n;
      if (x[0] > 0 && x[0] < 1 && x[1] > 0 && x[1] < 1) out.positions.push_back(x);
    }
  }
  out.geometry.cell_volume = d * d;
  return out;
}

struct NormalVelocity {
  double rms = 0.0, max = 0.0;
  std::size_t count = 0, inside = 0;
};

// Uniform flow at speed U along `wall` (fluid on its right) with the wall's line as the only body
// (a half-plane), in an open box [0, 1]^2 for t = 0.1: |v . n| / U of the particles within 3 h
// of the wall's middle half (the free edges of the box are >= 0.21 > c t + 2 h = 0.13 away from
// them).
NormalVelocity flow_along(const Segment& wall, const Lattice<2>& lattice, double speed,
                          const std::string& name) {
  const Vec<2> t = wall.unit_tangent();
  const Body half_plane{name, {wall.a - 3.0 * t, wall.b + 3.0 * t}, false};
  BoundarySpec<2> spec(
      BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 1), {FaceKind::open, FaceKind::open}));
  spec.bodies = {half_plane};
  Simulation<2> sim(uniform_particles(lattice, spec.bodies, 1.0, 1.0, speed * t), spec,
                    standard_scheme());
  NormalVelocity out;
  sim.run_until(0.05, [&](const StepReport&) {
    for (std::size_t i = 0; i < sim.n_real(); ++i)
      out.inside += inside(half_plane, sim.particles().x[i]);
  });
  const auto& p = sim.particles();
  double sum2 = 0.0;
  for (std::size_t i = 0; i < sim.n_real(); ++i) {
    const double s = wall.closest_parameter(p.x[i]);
    if (s < 0.25 || s > 0.75 || wall.line_distance(p.x[i]) > 3 * p.h[i]) continue;
    const double vn = p.v[i].dot(wall.right_normal()) / speed;
    out.max = std::max(out.max, std::abs(vn));
    sum2 += vn * vn;
    ++out.count;
  }
  out.rms = out.count ? std::sqrt(sum2 / double(out.count)) : 0.0;
  return out;
}

// Each wall of a triangle (its base between lattice rows, the other two inclined), with a
// uniform subsonic flow along it (U = 0.3, sound speed 1.18). On a lattice whose rows are
// parallel to the wall the mirror images continue the lattice: the flow stays exact. On the
// axis-aligned lattice the inclined walls cut the rows, particles sit at every distance from the
// wall and the density error of the cut lattice (up to 30%, polygon_walls.hpp) drives a normal
// velocity that does not scale with U: reported, and bounded by the measured value with margin.
// No particle ever enters the body.
TEST(SimulationOpen, UniformFlowAlongEachPolygonWallStaysUniformAndOutside) {
  const double spacing = 1.0 / 40, speed = 0.3;
  const Body triangle{"triangle", {Vec<2>(0.3, 0.3), Vec<2>(0.7, 0.3), Vec<2>(0.5, 0.62)}, true};
  const auto cubic = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 1), spacing);
  for (std::size_t s = 0; s < triangle.segment_count(); ++s) {
    const Segment wall = triangle.segment(s);
    const std::string name = "wall " + std::to_string(s);
    const NormalVelocity aligned =
        flow_along(wall, wall_aligned_lattice(wall, spacing), speed, name);
    const NormalVelocity cut = flow_along(wall, cubic, speed, name);
    std::printf(
        "%s: |v.n| / U, rows parallel: rms %.3g, max %.3g (%zu particles); axis lattice: "
        "rms %.3g, max %.3g (%zu)\n",
        name.c_str(), aligned.rms, aligned.max, aligned.count, cut.rms, cut.max, cut.count);
    ASSERT_GT(aligned.count, 20u);
    ASSERT_GT(cut.count, 20u);
    EXPECT_EQ(aligned.inside + cut.inside, 0u) << name;
    // What remains is the precursor of the rarefactions from the box's free edges (5.8e-4 at the
    // base, 0.21 from the bottom edge; 2e-5 at the others; it grows with t).
    EXPECT_TRUE(testing::close_abs(aligned.max, 0.0, 2e-3, name + " rows parallel, max |v.n| / U"));
    // Base between rows: the same lattice as the parallel one; inclined walls: 0.32 measured.
    EXPECT_TRUE(testing::close_abs(cut.max, 0.0, s == 0 ? 2e-3 : 0.5,
                                   name + " axis lattice, max |v.n| / U"));
  }
}

// The channel of the next tests: [0, 1 + margin] x [0, 0.25] at 40 per unit length, periodic in
// y, inflow on the left, outflow at x = 1.
struct Channel {
  ParticleSet<2> particles;
  BoundarySpec<2> spec;
  std::size_t row = 0;
};

Channel mach3_channel(const SimulationOptions& options) {
  const double spacing = 1.0 / 40, margin = 3 * spacing;
  const InflowState state;  // rho 1.4, p 1, c 1, speed 3
  const auto lattice =
      make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1 + margin, 0.25), spacing);
  Channel c;
  c.row = lattice.geometry.rows[1];
  c.particles = uniform_particles(lattice, {}, state.rho, state.p, Vec<2>(state.speed, 0));
  c.spec = BoundarySpec<2>(BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1 + margin, 0.25),
                                                  {FaceKind::open, FaceKind::periodic}));
  InflowSpec<2> in;
  in.lattice = lattice.geometry;
  in.state = state;
  const double h = CubicSpline::default_eta * spacing;
  in.depth = CubicSpline::support * (1 + options.skin) * h + 2 * spacing;
  in.first_id = static_cast<std::int64_t>(c.particles.size());
  c.spec.inflow = in;
  c.spec.outflows.push_back(OutflowSpec<2>{0, 1, 1.0, margin, spacing});
  return c;
}

// The reals of two runs, bit for bit: count, then id, x, v and u of each (the first difference
// named).
::testing::AssertionResult same_reals(const Simulation<2>& a, const Simulation<2>& b) {
  if (a.n_real() != b.n_real()) {
    return ::testing::AssertionFailure() << "n_real " << a.n_real() << " vs " << b.n_real();
  }
  const auto& p = a.particles();
  const auto& q = b.particles();
  for (std::size_t i = 0; i < a.n_real(); ++i) {
    if (p.id[i] != q.id[i] || p.x[i] != q.x[i] || p.v[i] != q.v[i] || p.u[i] != q.u[i]) {
      return ::testing::AssertionFailure() << "particle " << i << " (id " << p.id[i] << ") differs";
    }
  }
  return ::testing::AssertionSuccess();
}

// A restart at a sync point (the reals and the RunState, as a snapshot keeps them) repeats the
// uninterrupted run bit for bit, the inflow buffer resuming from the rows joined.
TEST(SimulationOpen, ChannelRestartsBitForBit) {
  const SimulationOptions options;
  Channel c = mach3_channel(options);
  Simulation<2> a(c.particles, c.spec, standard_scheme(), options);
  a.run_until(0.1);
  a.sync_point();
  ParticleSet<2> saved = a.particles();
  saved.resize(a.n_real());
  Simulation<2> b(saved, c.spec, standard_scheme(), options, a.state(), a.initial_totals());
  a.run_until(0.2);
  b.run_until(0.2);
  ASSERT_TRUE(same_reals(a, b));
  ASSERT_EQ(a.state().inflow_rows_joined, b.state().inflow_rows_joined);
  EXPECT_EQ(a.worst_errors().energy >= 0, true);
  EXPECT_EQ(a.state().boundary_work, b.state().boundary_work);
}

// With departures at the exit (outflow.hpp), the departed layer is state outside the particle
// set: passed back with restore_departed, the restarted run is again the same bit for bit, and
// in the measured domain the stream stays the inflow state as with copies.
TEST(SimulationOpen, ChannelWithDeparturesRestartsBitForBit) {
  const SimulationOptions options;
  Channel c = mach3_channel(options);
  c.spec.outflows[0].departure_mach = 0.1;
  Simulation<2> a(c.particles, c.spec, standard_scheme(), options);
  a.run_until(0.1);
  a.sync_point();
  ParticleSet<2> saved = a.particles();
  saved.resize(a.n_real());
  const auto departed = a.departed();
  ASSERT_EQ(departed.size(), 1u);
  ASSERT_GT(departed[0].size(), 0u);
  Simulation<2> b(saved, c.spec, standard_scheme(), options, a.state(), a.initial_totals());
  b.restore_departed(departed);
  EXPECT_THROW(b.restore_departed({}), std::invalid_argument);
  a.run_until(0.2);
  b.run_until(0.2);
  ASSERT_TRUE(same_reals(a, b));
  double dv = 0.0;
  const InflowState state;
  for (std::size_t i = 0; i < a.n_real(); ++i) {
    if (a.particles().x[i][0] <= 1.0) {
      dv = std::max(dv, (a.particles().v[i] - Vec<2>(state.speed, 0)).norm() / state.speed);
    }
  }
  EXPECT_TRUE(testing::close_abs(dv, 0.0, 2e-3, "max |v - V| / V in the measured domain"));
  EXPECT_TRUE(testing::close_abs(a.worst_errors().mass, 0.0, 1e-13, "mass balance"));
}

// The same through a restart file: the snapshot holds the reals, the RunState and the departed
// sets (/OutflowDeparted0), every field bit for bit, and the run resumed from it is the same.
TEST(SimulationOpen, ChannelWithDeparturesRestartsFromAFileBitForBit) {
  const SimulationOptions options;
  Channel c = mach3_channel(options);
  c.spec.outflows[0].departure_mach = 0.1;
  Simulation<2> a(c.particles, c.spec, standard_scheme(), options);
  a.run_until(0.1);
  a.sync_point();
  const auto path = std::filesystem::temp_directory_path() / "shockbench_departed_restart.h5";
  SnapshotMetadata<2> md;
  md.box = c.spec.box_faces.box;
  record_run_state(a, md);
  const auto departed = a.departed();
  write_snapshot(path, a.particles(), a.n_real(), md, std::span(departed));
  const Snapshot<2> snap = read_snapshot<2>(path);
  std::filesystem::remove(path);
  ASSERT_EQ(snap.departed.size(), 1u);
  ASSERT_EQ(snap.departed[0].size(), departed[0].size());
  for (std::size_t g = 0; g < departed[0].size(); ++g) {
    ASSERT_EQ(snap.departed[0].x[g], departed[0].x[g]) << g;
    ASSERT_EQ(snap.departed[0].v[g], departed[0].v[g]) << g;
    ASSERT_EQ(snap.departed[0].rho[g], departed[0].rho[g]) << g;
    ASSERT_EQ(snap.departed[0].id[g], departed[0].id[g]) << g;
  }
  const RestartState<2> restart = restart_state(snap.metadata);
  Simulation<2> b(snap.particles, c.spec, standard_scheme(), options, restart.state,
                  restart.initial);
  b.restore_departed(snap.departed);
  a.run_until(0.2);
  b.run_until(0.2);
  EXPECT_TRUE(same_reals(a, b));
}

// Mach 3 through a channel: inflow buffer on the left, outflow on the right, periodic in y. The
// state stays the inflow state, the particle count stays within one lattice row of the initial
// count, and the balances close with the boundary fluxes, for both integrators.
TEST(SimulationOpen, SupersonicChannelStaysUniformWithConstantCount) {
  const InflowState state;
  for (Integrator integrator : {Integrator::leapfrog_kdk, Integrator::predictor_corrector}) {
    const std::string name(to_string(integrator));
    SimulationOptions options;
    options.integrator = integrator;
    Channel c = mach3_channel(options);
    const std::size_t n0 = c.particles.size(), row = c.row;
    Simulation<2> sim(std::move(c.particles), c.spec, standard_scheme(), options);
    std::size_t lo = n0, hi = n0;
    // How far beyond the deletion plane a real particle waits for its removal, in kernel radii
    // less the step's own drift (the wait ends at the start of the step after it passes one).
    double waited = 0.0;
    const double exit_plane = c.spec.outflows[0].face + c.spec.outflows[0].margin;
    sim.run_until(0.5, [&](const StepReport& r) {
      lo = std::min(lo, sim.n_real());
      hi = std::max(hi, sim.n_real());
      for (std::size_t i = 0; i < sim.n_real(); ++i) {
        const double beyond = sim.particles().x[i][0] - exit_plane - state.speed * r.dt;
        waited = std::max(waited, beyond / (CubicSpline::support * sim.particles().h[i]));
      }
    });
    EXPECT_LE(waited, 1.0) << name;
    // Everything initially there has left (3 x 0.5 > 1 + margin) and been replaced.
    EXPECT_GT(sim.particles_joined(), n0) << name;
    EXPECT_LE(hi - lo, row) << name << ": count between " << lo << " and " << hi;
    double dv = 0.0, drho = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < sim.n_real(); ++i) {
      if (p.x[i][0] > 1.0) continue;  // the margin: the outflow layer's price (outflow.hpp)
      dv = std::max(dv, (p.v[i] - Vec<2>(state.speed, 0)).norm() / state.speed);
      drho = std::max(drho, std::abs(p.rho[i] / state.rho - 1));
    }
    std::printf(
        "%s: count %zu .. %zu (row %zu), max |v - V| / V %.3g, max |rho / rho0 - 1| %.3g, "
        "balances: mass %.3g, momentum %.3g, energy %.3g\n",
        name.c_str(), lo, hi, row, dv, drho, sim.worst_errors().mass,
        sim.worst_errors().momentum.maxCoeff(), sim.worst_errors().energy);
    // In the measured domain x <= 1. The summation density of the lattice exceeds rho0 by the
    // lattice sum factor (~1e-3, lattice_density.hpp) while the buffer keeps rho0: the only
    // disturbance.
    EXPECT_TRUE(testing::close_abs(dv, 0.0, 2e-3, name + " max |v - V| / V"));
    EXPECT_TRUE(testing::close_abs(drho, 0.0, 5e-3, name + " max |rho / rho0 - 1|"));
    EXPECT_TRUE(testing::close_abs(sim.worst_errors().mass, 0.0, 1e-13, name + " mass balance"));
    EXPECT_TRUE(testing::close_abs(sim.worst_errors().momentum.maxCoeff(), 0.0, 1e-4,
                                   name + " momentum balance"));
    // The integrators' own energy error (1e-3 in the Sod test of simulation_test).
    EXPECT_TRUE(testing::close_abs(sim.worst_errors().energy, 0.0, 1e-3, name + " energy balance"));
  }
}

// The corner switch inside the driver (corner_fix.hpp): off, no particle is touched and nothing
// is booked; on, with a reference entropy 1.5 times the flow's at a point in the channel, it
// resets the particles there at every step, changes the energy by far more than the balance's
// tolerance, and the balance still closes because the driver books that change as boundary work.
TEST(SimulationOpen, CornerSwitchResetsNearTheCornerAndBooksItsEnergy) {
  const SimulationOptions options;
  const InflowState state;
  for (bool enabled : {false, true}) {
    Channel c = mach3_channel(options);
    c.spec.corner_fix.options.enabled = enabled;
    c.spec.corner_fix.options.mode = CornerFixMode::internal_energy;
    c.spec.corner_fix.corners = {Vec<2>(0.5, 0.125)};
    c.spec.corner_fix.reference_entropy = 1.5 * entropy_function(state.p, state.rho, 1.4);
    Simulation<2> sim(std::move(c.particles), c.spec, standard_scheme(), options);
    std::size_t resets = 0, steps = 0, steps_without = 0;
    sim.run_until(0.05, [&](const StepReport& r) {
      resets += r.corner_resets;
      ++steps;
      steps_without += r.corner_resets == 0;
    });
    const double e0 = sim.initial_totals().total();
    std::printf("corner fix %s: %zu resets in %zu steps, booked energy %.3g of E0, balance %.3g\n",
                enabled ? "on" : "off", resets, steps, sim.corner_fix_energy() / e0,
                sim.worst_errors().energy);
    if (!enabled) {
      EXPECT_EQ(resets, 0u);
      EXPECT_EQ(sim.corner_fix_energy(), 0.0);
    } else {
      EXPECT_GT(resets, steps);  // several particles lie within 1.5 h of the point at any time
      EXPECT_EQ(steps_without, 0u);
      // Worth checking: the booked change (measured 4.0e-3 of E0) is 10x and more the balance's
      // tolerance below, so an unbooked fix would fail it.
      EXPECT_GT(std::abs(sim.corner_fix_energy()) / e0, 1e-3);
    }
    // Measured 1.1e-5 (off) and 6.9e-6 (on): the integrator's own error over 20 steps.
    EXPECT_TRUE(testing::close_abs(sim.worst_errors().energy, 0.0, 1e-4, "energy balance"));
    EXPECT_TRUE(testing::close_abs(sim.worst_errors().mass, 0.0, 1e-13, "mass balance"));
  }
}

}  // namespace
}  // namespace shockbench::solver
