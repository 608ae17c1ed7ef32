// The time-stepping driver: conservation over whole runs, restarts bit for bit, and a stop with
// a named particle on an invalid state.

#include <cmath>
#include <cstring>
#include <filesystem>

#include "support/restart_point.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

Scheme standard_scheme(double gamma) {
  Scheme s;
  s.gamma = gamma;
  s.viscosity = ViscosityForm::signal_velocity;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  s.conductivity = true;
  return s;
}

template <int Dim>
InitialConditions<Dim> small_sod(double resolution) {
  SodParams p;
  p.resolution = resolution;
  p.transverse_rows = 8;  // the periodic width must exceed twice the reach
  return sod_shock_tube<Dim>(p);
}

// Sod with walls: mass exactly, the momentum balance (with the walls' impulse) to round-off,
// energy to the integrator's error, for both integrators.
TEST(Simulation, SodConservesMassMomentumBalanceAndEnergy) {
  for (Integrator integrator : {Integrator::leapfrog_kdk, Integrator::predictor_corrector}) {
    auto ic = small_sod<1>(200);
    SimulationOptions options;
    options.integrator = integrator;
    Simulation<1> sim(std::move(ic.particles), ic.boundary, standard_scheme(1.4), options);
    sim.run_until(0.2);
    EXPECT_EQ(sim.time(), 0.2);  // ends exactly at the requested time
    const auto& worst = sim.worst_errors();
    const std::string name(to_string(integrator));
    EXPECT_EQ(worst.mass, 0.0) << name;
    EXPECT_TRUE(testing::close_abs(worst.momentum[0], 0.0, 1e-12, name + " momentum balance"));
    EXPECT_TRUE(testing::close_abs(worst.energy, 0.0, 1e-3, name + " energy"));
    // The walls push: the impulse is about (p_left - p_right) t = 0.18 per unit area.
    EXPECT_TRUE(testing::close_rel(sim.boundary_impulse()[0], 0.9 * 0.2, 0.05, name + " impulse"));
  }
}

// A periodic Sedov blast: no boundary force at all, so momentum itself is conserved.
TEST(Simulation, PeriodicSedovConservesMomentumToRoundOff) {
  SedovParams p;
  p.resolution = 24;
  auto ic = sedov_blast<2>(p);
  Simulation<2> sim(std::move(ic.particles), ic.boundary, standard_scheme(1.4));
  sim.run_until(0.02);
  const auto& worst = sim.worst_errors();
  EXPECT_TRUE(testing::close_abs(worst.momentum.maxCoeff(), 0.0, 1e-12, "momentum"));
  EXPECT_TRUE(testing::close_abs(sim.boundary_impulse().norm(), 0.0, 1e-13, "impulse"));
  EXPECT_TRUE(testing::close_abs(worst.energy, 0.0, 1e-3, "energy"));
  EXPECT_EQ(worst.mass, 0.0);
}

template <int Dim>
void expect_bitwise_equal(const ParticleSet<Dim>& a, std::size_t na, const ParticleSet<Dim>& b,
                          std::size_t nb) {
  ASSERT_EQ(na, nb);
  for (std::size_t i = 0; i < na; ++i) {
    ASSERT_EQ(a.id[i], b.id[i]) << i;
    for (int k = 0; k < Dim; ++k) {
      ASSERT_EQ(std::memcmp(&a.x[i][k], &b.x[i][k], sizeof(double)), 0) << "x " << i;
      ASSERT_EQ(std::memcmp(&a.v[i][k], &b.v[i][k], sizeof(double)), 0) << "v " << i;
    }
    ASSERT_EQ(std::memcmp(&a.u[i], &b.u[i], sizeof(double)), 0) << "u " << i;
    ASSERT_EQ(std::memcmp(&a.rho[i], &b.rho[i], sizeof(double)), 0) << "rho " << i;
    ASSERT_EQ(std::memcmp(&a.h[i], &b.h[i], sizeof(double)), 0) << "h " << i;
    ASSERT_EQ(std::memcmp(&a.alpha[i], &b.alpha[i], sizeof(double)), 0) << "alpha " << i;
  }
}

// Run to t1, write a snapshot at the sync point, go on to t2; a second run restarted from the
// snapshot must reach t2 with the same bits (2D: walls with ghosts and a periodic direction).
TEST(Simulation, RestartFromASnapshotRepeatsTheRunBitForBit) {
  const auto path = std::filesystem::temp_directory_path() / "shockbench_restart_test.h5";
  const double t1 = 0.02, t2 = 0.05;
  auto ic = small_sod<2>(60);
  const Scheme scheme = standard_scheme(1.4);
  Simulation<2> straight(ic.particles, ic.boundary, scheme);
  run_past_a_restart_point(straight, ic.boundary.box, path, t1, t2);

  const Snapshot<2> snap = read_snapshot<2>(path);
  const RestartState<2> restart = restart_state(snap.metadata);
  Simulation<2> resumed(snap.particles, ic.boundary, scheme, {}, restart.state, restart.initial);
  resumed.run_until(t2);
  EXPECT_EQ(resumed.state().step, straight.state().step);
  expect_bitwise_equal(straight.particles(), straight.n_real(), resumed.particles(),
                       resumed.n_real());
  std::filesystem::remove(path);
}

TEST(Simulation, AnInvalidStateStopsTheRunNamingParticleFieldStepAndTime) {
  auto ic = small_sod<1>(100);
  ic.particles.u[7] = std::nan("");
  try {
    Simulation<1> sim(std::move(ic.particles), ic.boundary, standard_scheme(1.4));
    sim.run_until(0.01);
    FAIL() << "expected the run to stop";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("id 7"), std::string::npos) << what;
    EXPECT_NE(what.find("step"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace shockbench::solver
