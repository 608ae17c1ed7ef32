// The regularization wired into runs (regularization_driver.hpp, Simulation::remap):
//  - the scatter transfer conserves mass, momentum and total energy to 1e-12 through a run step,
//    and the integrator's own conservation record does not see the remap;
//  - a remap that does change the totals (the uncorrected gather) is booked as remap drift, not
//    as integrator error;
//  - regularizing a state already on the lattice changes nothing (round-off), walls included;
//  - a linear velocity and energy field survives the gather transfer exactly in the interior;
//  - after regularizations in a run next to a wall, every lattice cell holds exactly one particle.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/regularization/regularization_driver.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

Scheme stepwise_scheme(double eta) {
  Scheme s;
  s.eta = eta;
  s.smoothing = SmoothingMode::stepwise;
  s.pair_kernel = PairKernel::kernel_average;
  s.momentum = MomentumForm::monaghan92;
  s.viscosity = ViscosityForm::alpha_beta;
  s.viscosity_switch = ViscositySwitch::none;
  s.conductivity = false;
  return s;
}

template <int Dim>
RegularizationPlan<Dim> plan_of(const LevelHierarchy& levels, int interval) {
  RegularizationPlan<Dim> plan;
  plan.levels = levels;
  plan.trigger.interval = interval;
  plan.start = StartRule::none;
  return plan;
}

// Two levels in a 2D box (fine half x >= 0.5), particles on the nodes, perturbed, random fields.
ParticleSet<2> disordered_two_level(const BoxFaces<2>& domain, const LevelHierarchy& levels,
                                    std::uint32_t seed) {
  auto grid = make_level_grid(domain.box, levels);
  LevelRegions<2> regions;
  regions.boxes.push_back({1, Vec<2>(0.5, 0.0), Vec<2>(1.0, 1.0)});
  apply_level_regions(grid, regions, levels);
  auto p = test::particles_on_nodes(make_level_nodes<2>(grid, {}), levels, 1.0);
  test::perturb(p, domain, levels.eta, 0.3, seed, Vec<2>(0.4, -0.2));
  return p;
}

template <int Dim>
double relative(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

TEST(RegularizationRun, ScatterConservesThroughARunStep) {
  // The SPH kernel and the M4' kernel (whose negative lobes trigger the positive fallback on
  // this disordered set: counted below).
  for (const auto smoothing : {TransferSmoothing::particle, TransferSmoothing::m4prime}) {
    const auto domain = test::uniform_domain<2>(FaceKind::periodic);
    const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 1};
    Simulation<2> sim(disordered_two_level(domain, levels, 7), domain, stepwise_scheme(1.5));
    auto plan = plan_of<2>(levels, 1);
    plan.transfer.smoothing = smoothing;
    plan.regions.boxes.push_back({1, Vec<2>(0.5, 0.0), Vec<2>(1.0, 1.0)});
    Regularizer<2> reg(plan, domain);
    for (int step = 0; step < 3; ++step) {
      sim.step(1.0);
      const ConservedTotals<2> before = sim.totals();
      ASSERT_EQ(reg.after_step(sim), TriggerReason::interval);
      const ConservedTotals<2> after = sim.totals();
      EXPECT_TRUE(close_rel(after.mass, before.mass, 1e-12, "mass through the remap"));
      EXPECT_TRUE(
          close_rel(after.total(), before.total(), 1e-12, "total energy through the remap"));
      const double scale = std::sqrt(2.0 * before.mass * before.total());
      for (int k = 0; k < 2; ++k) {
        EXPECT_TRUE(close_abs(after.momentum[k] / scale, before.momentum[k] / scale, 1e-12,
                              "momentum through the remap / sqrt(2 M E)"));
      }
    }
    EXPECT_EQ(reg.summary().count, 3u);
    EXPECT_EQ(sim.remaps(), 3u);
    EXPECT_TRUE(close_abs(sim.remap_drift().mass, 0.0, 3e-12, "summed remap mass drift"));
    EXPECT_TRUE(close_abs(sim.remap_drift().energy, 0.0, 3e-12, "summed remap energy drift"));
    EXPECT_TRUE(close_abs(reg.summary().worst_drift.momentum.maxCoeff(), 0.0, 1e-12,
                          "worst remap momentum drift"));
    // Periodic box, symmetric pair forces: the integrator conserves mass and momentum exactly too.
    EXPECT_TRUE(close_abs(sim.worst_errors().mass, 0.0, 1e-12, "integrator mass error"));
    EXPECT_TRUE(close_abs(sim.worst_errors().momentum.maxCoeff(), 0.0, 1e-12,
                          "integrator momentum error (mean_h and kernel_average forces)"));
    std::printf("[scatter %s] positive-kernel fallbacks over 3 regularizations: %zu\n",
                std::string(to_string(smoothing)).c_str(), reg.summary().positive_kernel_fallbacks);
  }
}

// The uncorrected gather changes the mass by the lattice-sum error; the run books it as remap
// drift and keeps the integrator's record clean.
TEST(RegularizationRun, RemapDriftIsBookedApartFromTheIntegrator) {
  const auto domain = test::uniform_domain<2>(FaceKind::periodic);
  const LevelHierarchy levels{.h0 = 1.2 / 16.0, .eta = 1.2, .max_level = 0};
  auto p = test::particles_on_nodes(make_level_nodes<2>(make_level_grid(domain.box, levels), {}),
                                    levels, 1.0);
  test::perturb(p, domain, levels.eta, 0.2, 11);
  Simulation<2> sim(std::move(p), domain, stepwise_scheme(1.2));
  auto plan = plan_of<2>(levels, 1);
  plan.transfer.transfer = TransferKind::gather;
  plan.transfer.gather_correction = GatherCorrection::none;
  Regularizer<2> reg(plan, domain);
  sim.step(1.0);
  const double m_before = sim.totals().mass;
  reg.after_step(sim);
  const double change = relative<2>(sim.totals().mass, m_before);
  std::printf("[remap booking] uncorrected gather: mass change %.3e, remap drift %.3e\n", change,
              sim.remap_drift().mass);
  EXPECT_GT(change, 1e-5);
  EXPECT_TRUE(close_rel(sim.remap_drift().mass, change, 1e-9, "remap drift = the change"));
  sim.step(1.0);
  EXPECT_TRUE(close_abs(sim.worst_errors().mass, 0.0, 1e-13, "integrator mass error after it"));
}

// A restart between two regularizations (the reals and RunState, as a snapshot keeps them, plus
// the Regularizer's state) repeats the uninterrupted run bit for bit: every 4 steps by count, by
// displacement in between, with dynamic refinement (2 levels). Without the state the restarted
// run regularizes at other steps and parts from it.
TEST(RegularizationRun, RestartWithTheRegularizerStateRepeatsTheRunBitForBit) {
  const auto domain = test::uniform_domain<2>(FaceKind::periodic);
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 1};
  auto plan = plan_of<2>(levels, 4);
  plan.trigger.max_displacement = 0.05;
  plan.refine = true;
  plan.criterion.field = RefinementField::density;
  plan.criterion.r_up = 0.05;
  plan.criterion.r_down = 0.01;
  const Scheme scheme = stepwise_scheme(1.5);
  for (const bool with_state : {true, false}) {
    Simulation<2> a(disordered_two_level(domain, levels, 5), domain, scheme);
    Regularizer<2> ra(plan, domain);
    for (int k = 0; k < 6; ++k) {
      a.step(1.0);
      ra.after_step(a);
    }
    a.sync_point();
    ParticleSet<2> saved = a.particles();
    saved.resize(a.n_real());
    Simulation<2> b(saved, domain, scheme, {}, a.state(), a.initial_totals());
    Regularizer<2> rb(plan, domain);
    if (with_state) rb.restore(ra.state());
    std::size_t differing = 0;
    for (int k = 0; k < 9; ++k) {
      a.step(1.0);
      b.step(1.0);
      ra.after_step(a);
      rb.after_step(b);
    }
    ASSERT_GE(ra.summary().count, 2u);
    if (a.n_real() != b.n_real()) {
      differing = a.n_real();
    } else {
      for (std::size_t i = 0; i < a.n_real(); ++i) {
        differing += a.particles().x[i] != b.particles().x[i]
                     || a.particles().v[i] != b.particles().v[i]
                     || a.particles().u[i] != b.particles().u[i]
                     || a.particles().id[i] != b.particles().id[i];
      }
    }
    std::printf("[restart] %s the regularizer state: %zu of %zu particles differ\n",
                with_state ? "with" : "without", differing, a.n_real());
    if (with_state) {
      EXPECT_EQ(differing, 0u);
    } else {
      EXPECT_GT(differing, 0u) << "the test could not tell a restart without the state apart";
    }
  }
  // A state from another hierarchy is refused.
  Regularizer<2> other(plan_of<2>(LevelHierarchy{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 0}, 4),
                       domain);
  Regularizer<2> mine(plan, domain);
  EXPECT_THROW(mine.restore(other.state()), std::invalid_argument);
}

// A level jump's own gradients (the sums across it are off by a few per cent: the indicator
// reads 0.057 there in a uniform state at rest, 0.002 elsewhere) must not flag it: with r_up below
// that, counting them grows the fine region by the buffer at every regularization. A static fine
// box in a uniform state stays exactly that box.
TEST(RegularizationRun, ALevelJumpDoesNotFlagItself) {
  const auto domain = test::uniform_domain<2>(FaceKind::periodic);
  const LevelHierarchy levels{.h0 = 1.2 / 8.0, .eta = 1.2, .max_level = 1};
  auto plan = plan_of<2>(levels, 1);
  plan.regions.boxes.push_back({1, Vec<2>(0.5, 0.0), Vec<2>(1.0, 1.0)});
  plan.refine = true;
  plan.criterion.r_up = 0.04;
  plan.criterion.r_down = 0.01;
  auto grid = make_level_grid(domain.box, levels);
  apply_level_regions(grid, plan.regions, levels);
  auto p = test::particles_on_nodes(make_level_nodes<2>(grid, {}), levels, 1.0);
  for (auto& u : p.u) u = 1.0;  // at rest, p = 0.4 everywhere
  const std::size_t n0 = p.size();
  Simulation<2> sim(std::move(p), domain, stepwise_scheme(1.2));
  Regularizer<2> reg(plan, domain);
  for (int k = 0; k < 3; ++k) {
    sim.step(1.0);
    reg.after_step(sim);
  }
  std::size_t fine_cells = 0;
  for (const auto level : reg.grid().level) fine_cells += level;
  EXPECT_EQ(fine_cells, reg.grid().size() / 2) << "the static half only";
  EXPECT_EQ(sim.n_real(), n0);
}

// Key of a lattice position (sub-cell index at the finest spacing).
std::pair<long, long> key_of(const Vec<2>& x, double fine) {
  return {std::lround(x[0] / fine - 0.5), std::lround(x[1] / fine - 0.5)};
}

TEST(RegularizationRun, OnTheLatticeNothingChangesWallsIncluded) {
  const auto domain = BoxFaces<2>::with_axes(Vec<2>::Zero(), Vec<2>(1.0, 0.75),
                                             {FaceKind::wall, FaceKind::periodic});
  for (const double eta : {1.2, 1.5}) {
    for (const auto smoothing : {TransferSmoothing::particle, TransferSmoothing::m4prime}) {
      const LevelHierarchy levels{.h0 = eta / 16.0, .eta = eta, .max_level = 0};
      auto p = test::particles_on_nodes(
          make_level_nodes<2>(make_level_grid(domain.box, levels), {}), levels, 1.3);
      for (std::size_t i = 0; i < p.size(); ++i) {
        p.v[i] = Vec<2>(0.0, 0.35);  // along the wall: a uniform state the walls keep
        p.u[i] = 2.5;
      }
      Simulation<2> sim(std::move(p), domain, stepwise_scheme(eta));
      std::map<std::pair<long, long>, std::size_t> old_at;
      const ParticleSet<2> old = sim.particles();
      const double d = levels.spacing(0);
      for (std::size_t i = 0; i < sim.n_real(); ++i) old_at[key_of(old.x[i], d)] = i;
      auto plan = plan_of<2>(levels, 1);
      plan.transfer.smoothing = smoothing;
      Regularizer<2> reg(plan, domain);
      reg.regularize_now(sim);
      ASSERT_EQ(sim.n_real(), old_at.size());
      double dx = 0, dm = 0, dv = 0, du = 0, drho = 0;
      const auto& q = sim.particles();
      for (std::size_t i = 0; i < sim.n_real(); ++i) {
        const auto it = old_at.find(key_of(q.x[i], d));
        ASSERT_NE(it, old_at.end());
        const std::size_t j = it->second;
        dx = std::max(dx, (q.x[i] - old.x[j]).norm() / d);
        dm = std::max(dm, relative<2>(q.m[i], old.m[j]));
        dv = std::max(dv, (q.v[i] - old.v[j]).norm());
        du = std::max(du, relative<2>(q.u[i], old.u[j]));
        drho = std::max(drho, relative<2>(q.rho[i], old.rho[j]));
      }
      EXPECT_TRUE(close_abs(dx, 0.0, 1e-12, "position change / Delta"));
      EXPECT_TRUE(close_abs(dm, 0.0, 1e-12, "relative mass change"));
      EXPECT_TRUE(close_abs(dv, 0.0, 1e-12, "velocity change"));
      EXPECT_TRUE(close_abs(du, 0.0, 1e-12, "relative energy change"));
      EXPECT_TRUE(close_abs(drho, 0.0, 1e-12, "relative change of the summation density"));
    }
  }
}

TEST(RegularizationRun, GatherKeepsALinearFieldInTheInterior) {
  const auto domain = test::uniform_domain<2>(FaceKind::wall);
  const LevelHierarchy levels{.h0 = 1.5 / 24.0, .eta = 1.5, .max_level = 0};
  auto p = test::particles_on_nodes(make_level_nodes<2>(make_level_grid(domain.box, levels), {}),
                                    levels, 1.0);
  test::perturb(p, domain, levels.eta, 0.25, 3);
  const auto v_of = [](const Vec<2>& x) {
    return Vec<2>(0.3 + 0.8 * x[0] - 0.5 * x[1], -0.1 + 0.2 * x[0] + 0.6 * x[1]);
  };
  const auto u_of = [](const Vec<2>& x) { return 1.0 + 0.5 * x[0] - 0.25 * x[1]; };
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i] = v_of(p.x[i]);
    p.u[i] = u_of(p.x[i]);
  }
  Simulation<2> sim(std::move(p), domain, stepwise_scheme(1.5));
  auto plan = plan_of<2>(levels, 1);
  plan.transfer.transfer = TransferKind::gather;
  plan.transfer.gather_correction = GatherCorrection::linear;
  plan.transfer.gather_variables = GatherVariables::primitive;
  Regularizer<2> reg(plan, domain);
  reg.regularize_now(sim);
  const auto& q = sim.particles();
  const double margin = 2.0 * 2.0 * levels.h0;  // two supports from every wall
  double dv = 0, du = 0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < sim.n_real(); ++i) {
    const Vec<2>& x = q.x[i];
    if (x.minCoeff() < margin || x.maxCoeff() > 1.0 - margin) continue;
    ++checked;
    dv = std::max(dv, (q.v[i] - v_of(x)).norm());
    du = std::max(du, std::abs(q.u[i] - u_of(x)));
  }
  EXPECT_GT(checked, 50u);
  EXPECT_TRUE(close_abs(dv, 0.0, 1e-11, "linear v after the gather, interior"));
  EXPECT_TRUE(close_abs(du, 0.0, 1e-11, "linear u after the gather, interior"));
}

TEST(RegularizationRun, NoHolesOrOverlapsNextToAWallAfterRunning) {
  const auto domain = BoxFaces<2>::with_axes(Vec<2>::Zero(), Vec<2>(1.0, 0.5),
                                             {FaceKind::wall, FaceKind::periodic});
  const LevelHierarchy levels{.h0 = 1.2 / 16.0, .eta = 1.2, .max_level = 1};
  auto p = test::particles_on_nodes(make_level_nodes<2>(make_level_grid(domain.box, levels), {}),
                                    levels, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.u[i] = 1.0;
    p.v[i] = Vec<2>(-0.5 * (1.0 - p.x[i][0]), 0.3 * std::sin(2.0 * 3.14159265 * p.x[i][1] / 0.5));
  }
  Simulation<2> sim(std::move(p), domain, stepwise_scheme(1.2));
  auto plan = plan_of<2>(levels, 4);
  plan.regions.boxes.push_back({1, Vec<2>(0.0, 0.0), Vec<2>(0.25, 0.5)});  // fine at the wall
  Regularizer<2> reg(plan, domain);
  for (int step = 0; step < 8; ++step) {
    sim.step(10.0);
    reg.after_step(sim);
  }
  ASSERT_EQ(reg.summary().count, 2u);
  // One particle per sub-cell of every coarse cell, at the sub-cell centre.
  const LevelGrid<2>& grid = reg.grid();
  std::map<std::pair<std::size_t, std::size_t>, int> count;  // (coarse cell, sub-cell)
  const auto& q = sim.particles();
  for (std::size_t i = 0; i < sim.n_real(); ++i) {
    const auto c = grid.cell_of(q.x[i]);
    ASSERT_TRUE(c.has_value());
    const int k = grid.level[*c];
    ASSERT_EQ(q.level[i], k);
    const std::size_t n = std::size_t(1) << k;
    const Vec<2> local = (q.x[i] - grid.centre(*c)).cwiseQuotient(grid.cell_size);
    const auto sx = std::size_t(std::floor((local[0] + 0.5) * double(n)));
    const auto sy = std::size_t(std::floor((local[1] + 0.5) * double(n)));
    ++count[{*c, sx + n * sy}];
  }
  std::size_t expected = 0;
  for (std::size_t c = 0; c < grid.size(); ++c) expected += std::size_t(1) << (2 * grid.level[c]);
  EXPECT_EQ(count.size(), expected) << "sub-cells with a particle";
  int worst = 0;
  for (const auto& [cell, n] : count) worst = std::max(worst, n);
  EXPECT_EQ(worst, 1) << "largest number of particles in one sub-cell";
  EXPECT_EQ(sim.n_real(), expected);
}

}  // namespace
}  // namespace shockbench::solver
