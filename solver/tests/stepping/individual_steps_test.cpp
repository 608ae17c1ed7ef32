// Individual time steps: the integer timeline's bins, the limiter and wake-up rules, and whole
// runs: one bin for everyone is the global run bit for bit; a Sedov blast on many bins keeps the
// energy of the global run and its momentum to round-off, and does less work; without the
// wake-up it does not last.

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "support/restart_point.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/solver/stepping/time_bins.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

TEST(TimeBins, TheBinIsTheCoarsestWhoseStepDoesNotExceedTheCriterion) {
  EXPECT_EQ(bin_for(1.0, 1.0), 0);
  EXPECT_EQ(bin_for(7.0, 1.0), 0);  // capped at the longest step
  EXPECT_EQ(bin_for(0.25, 1.0), 2);
  EXPECT_EQ(bin_for(std::nextafter(0.25, 0.0), 1.0), 3);
  EXPECT_EQ(bin_for(0.3, 0.6), 1);
  EXPECT_EQ(bin_for(std::ldexp(1.0, -kMaxBin), 1.0), kMaxBin);
  EXPECT_THROW(bin_for(std::ldexp(1.0, -kMaxBin - 1), 1.0), std::invalid_argument);
  EXPECT_THROW(bin_for(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(bin_for(NAN, 1.0), std::invalid_argument);
  EXPECT_EQ(step_of(3, 0.5), 0.0625);
}

TEST(TimeBins, StepsBeginOnlyWhereTheirBinsBoundariesAre) {
  EXPECT_TRUE(on_boundary(0, 0));
  EXPECT_TRUE(on_boundary(2, 3 * ticks_per_step(2)));
  EXPECT_FALSE(on_boundary(1, ticks_per_step(2)));
  // At a boundary of bin 3 that is not one of bin 2, no coarser bin than 3 can begin.
  EXPECT_EQ(aligned_bin(0, 3 * ticks_per_step(3)), 3);
  EXPECT_EQ(aligned_bin(1, 2 * ticks_per_step(3)), 2);
  EXPECT_EQ(aligned_bin(5, 2 * ticks_per_step(3)), 5);  // finer bins are always aligned
}

TEST(TimeBins, TheLimiterAndTheWakeUpKeepNeighboursWithinTheLimit) {
  // Own bin 1, a neighbour on 6, limit 2: at least bin 4.
  EXPECT_EQ(limited_bin(1, 6, 2, 0), 4);
  EXPECT_EQ(limited_bin(5, 6, 2, 0), 5);
  EXPECT_EQ(limited_bin(1, 6, 1, 0), 5);
  EXPECT_TRUE(must_wake(1, 4, 2));
  EXPECT_FALSE(must_wake(2, 4, 2));
}

Scheme blast_scheme() {
  Scheme s;
  s.gamma = 1.4;
  s.viscosity = ViscosityForm::signal_velocity;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  s.conductivity = true;
  return s;
}

struct Outcome {
  ParticleSet<2> particles;
  std::size_t n = 0, updates = 0, woken = 0, steps = 0;
  double energy_error = 0.0, momentum_error = 0.0;
  double end_energy_error = 0.0;  // at the last sync point, where every step has ended
};

Outcome run_sedov(int resolution, double t_end, SimulationOptions options) {
  SedovParams p;
  p.resolution = resolution;
  auto ic = sedov_blast<2>(p);
  Simulation<2> sim(std::move(ic.particles), ic.boundary, blast_scheme(), options);
  Outcome out;
  // Two sync points, as a run with one output between start and end.
  for (const double t : {0.5 * t_end, t_end}) {
    while (sim.time() < t) {
      const StepReport r = sim.step(t);
      out.updates += r.active;
      out.woken += r.woken;
      ++out.steps;
    }
  }
  out.particles = sim.particles();
  out.n = sim.n_real();
  out.energy_error = sim.worst_errors().energy;
  const auto t0 = sim.initial_totals();
  out.end_energy_error = (sim.totals().total() - t0.total()) / t0.total();
  out.momentum_error = sim.worst_errors().momentum.maxCoeff();
  return out;
}

// Everyone on bin 0 (the cap on the step binds every particle): the global run's bits.
TEST(IndividualSteps, OneBinForEveryoneIsTheGlobalRunBitForBit) {
  SimulationOptions global;
  global.dt_max = std::ldexp(1.0, -13);
  SimulationOptions individual = global;
  individual.individual_steps = true;
  const Outcome a = run_sedov(24, std::ldexp(1.0, -8), global);
  const Outcome b = run_sedov(24, std::ldexp(1.0, -8), individual);
  ASSERT_EQ(a.n, b.n);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.updates, b.updates);
  const auto same = [&](const auto& x, const auto& y, const char* field) {
    for (std::size_t i = 0; i < a.n; ++i)
      ASSERT_EQ(std::memcmp(&x[i], &y[i], sizeof(x[i])), 0) << field << " of particle " << i;
  };
  same(a.particles.x, b.particles.x, "x");
  same(a.particles.v, b.particles.v, "v");
  same(a.particles.u, b.particles.u, "u");
  same(a.particles.rho, b.particles.rho, "rho");
  same(a.particles.h, b.particles.h, "h");
  same(a.particles.alpha, b.particles.alpha, "alpha");
}

// The blast on its own bins: energy as well kept as by the global run, momentum to round-off
// (every pair is kicked on both sides alike: docs/individual-time-steps.md), far fewer updates.
// With the wake-up off the shock runs into gas asleep on long steps, whose own step is then far
// too long for it: its energy turns negative and the run stops.
TEST(IndividualSteps, ASedovBlastKeepsItsEnergyAndMomentumAndLastsOnlyWithTheWakeUp) {
  SimulationOptions global;
  SimulationOptions individual;
  individual.individual_steps = true;
  SimulationOptions asleep = individual;
  asleep.wake_up = false;
  const double t = 0.1;
  const Outcome g = run_sedov(48, t, global);
  const Outcome i = run_sedov(48, t, individual);
  std::printf("updates: global %zu, individual %zu (woken %zu)\n", g.updates, i.updates, i.woken);
  std::printf("energy: global %.3e, individual %.3e\n", g.energy_error, i.energy_error);
  std::printf("momentum: global %.3e, individual %.3e\n", g.momentum_error, i.momentum_error);
  EXPECT_LT(double(i.updates), 0.5 * double(g.updates));
  EXPECT_GT(i.woken, 0u);
  // The balances are checked at the sync points, where every step has ended (simulation.hpp).
  EXPECT_GE(std::abs(i.energy_error), std::abs(i.end_energy_error));
  EXPECT_LT(std::abs(i.energy_error), 1e-3);
  EXPECT_LT(i.momentum_error, 1e-15);
  try {
    run_sedov(48, t, asleep);
    ADD_FAILURE() << "the blast ran into sleeping gas without harm";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("u = -"), std::string::npos) << e.what();
  }
}

// A restart from a snapshot at a sync point repeats the run bit for bit: the snapshot carries the
// signal velocities the first bins read (restart.hpp).
TEST(IndividualSteps, ARestartAtASyncPointRepeatsTheRunBitForBit) {
  const auto path = std::filesystem::temp_directory_path() / "shockbench_individual_restart.h5";
  const double t1 = 0.01, t2 = 0.025;
  SedovParams params;
  params.resolution = 24;
  const auto ic = sedov_blast<2>(params);
  SimulationOptions options;
  options.individual_steps = true;
  Simulation<2> straight(ic.particles, ic.boundary, blast_scheme(), options);
  run_past_a_restart_point(straight, ic.boundary.box, path, t1, t2);

  const Snapshot<2> snap = read_snapshot<2>(path);
  RestartState<2> restart = restart_state(snap.metadata);
  ASSERT_EQ(restart.signal_velocities.size(), snap.particles.size());
  Simulation<2> resumed(snap.particles, ic.boundary, blast_scheme(), options, restart.state,
                        restart.initial);
  resumed.restore_signal_velocities(std::move(restart.signal_velocities));
  resumed.run_until(t2);
  EXPECT_EQ(resumed.state().step, straight.state().step);
  ASSERT_EQ(resumed.n_real(), straight.n_real());
  const auto& a = straight.particles();
  const auto& b = resumed.particles();
  for (std::size_t i = 0; i < a.size() && i < straight.n_real(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]) << i;
    ASSERT_EQ(std::memcmp(&a.x[i], &b.x[i], sizeof(a.x[i])), 0) << "x " << i;
    ASSERT_EQ(std::memcmp(&a.v[i], &b.v[i], sizeof(a.v[i])), 0) << "v " << i;
    ASSERT_EQ(std::memcmp(&a.u[i], &b.u[i], sizeof(double)), 0) << "u " << i;
    ASSERT_EQ(std::memcmp(&a.rho[i], &b.rho[i], sizeof(double)), 0) << "rho " << i;
  }
  // Without the signal velocities the restart is refused, not guessed.
  Simulation<2> blind(snap.particles, ic.boundary, blast_scheme(), options, restart.state,
                      restart.initial);
  EXPECT_THROW(blind.step(t2), std::logic_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace shockbench::solver
