// SmoothingMode::stepwise with the symmetric pair kernels (Scheme::pair_kernel) in the real
// density and force passes, on a uniform state at rest with a level jump through it (docs/method.md
// sec. 2, its closing test):
//  - the Simulation's density and acceleration equal a brute-force evaluation of
//      rho_i = sum_j m_j W_ij (self included),
//      a_i = -sum_j m_j (P/rho_i^2 + P/rho_j^2) grad_i W_ij,
//    W_ij = W((h_i + h_j)/2) or [W(h_i) + W(h_j)]/2 (level_pair.hpp), to round-off;
//  - the total force vanishes (momentum exact across the jump);
//  - the spurious acceleration and density error at the jump, as functions of eta, printed and
//    bounded, and the velocity the jump drives over a few sound-crossing times of h_0.
//
// 2D periodic box 2 x 0.75, Delta_0 = 1/16: level 0 for x < 1, level 1 for x >= 1 (jumps at x = 1
// and x = 0 = 2), m = rho0 V, P = 1 (u = P / ((gamma - 1) rho0)), v = 0.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_pair.hpp>
#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

constexpr double rho0 = 1.0;
constexpr double pressure = 1.0;
constexpr double gamma_gas = 1.4;

BoxFaces<2> jump_domain() {
  return BoxFaces<2>::with_axes(Vec<2>(0.0, 0.0), Vec<2>(2.0, 0.75),
                                {FaceKind::periodic, FaceKind::periodic});
}

double distance_to_jump(double x) {
  return std::min({std::abs(x - 1.0), x, 2.0 - x});
}

ParticleSet<2> jump_state(const LevelHierarchy& levels) {
  auto grid = make_level_grid(jump_domain().box, levels);
  LevelRegions<2> regions;
  regions.boxes.push_back({1, Vec<2>(1.0, 0.0), Vec<2>(2.0, 0.75)});
  apply_level_regions(grid, regions, levels);
  auto p = test::particles_on_nodes(make_level_nodes<2>(grid, {}), levels, rho0);
  for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = pressure / ((gamma_gas - 1.0) * rho0);
  return p;
}

Scheme jump_scheme(double eta, PairKernel pair) {
  Scheme s;
  s.eta = eta;
  s.gamma = gamma_gas;
  s.smoothing = SmoothingMode::stepwise;
  s.pair_kernel = pair;
  s.momentum = MomentumForm::monaghan92;
  s.viscosity = ViscosityForm::alpha_beta;
  s.viscosity_switch = ViscositySwitch::none;
  s.conductivity = false;
  return s;
}

PairSmoothing as_pair_smoothing(PairKernel k) {
  return k == PairKernel::mean_h ? PairSmoothing::mean_h : PairSmoothing::kernel_average;
}

struct Oracle {
  std::vector<double> rho;
  std::vector<Vec<2>> a;
};

// The brute-force evaluation of the header, with the particles' own rho in the force (as the
// force pass reads them) so that density and force are checked separately.
Oracle brute_force(const ParticleSet<2>& p, std::size_t n, const Box<2>& box, PairKernel pair) {
  using K = Kernel<CubicSpline, 2>;
  ParticleSet<2> real = p;
  real.resize(n);
  const auto neighbours = brute_force_neighbours(real, box, K::support);
  const PairSmoothing s = as_pair_smoothing(pair);
  Oracle o;
  o.rho.assign(n, 0.0);
  o.a.assign(n, Vec<2>::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    o.rho[i] = real.m[i] * K::W(0.0, real.h[i]);
    for (const std::uint32_t j : neighbours.of(i)) {
      const Vec<2> d = box.separation(real.x[i], real.x[j]);
      const double r = d.norm();
      const KernelSample w = pair_kernel<K>(s, r, real.h[i], real.h[j]);
      o.rho[i] += real.m[j] * w.w;
      const double pi = real.p[i] / (real.rho[i] * real.rho[i]);
      const double pj = real.p[j] / (real.rho[j] * real.rho[j]);
      o.a[i] -= real.m[j] * (pi + pj) * w.dwdr / r * d;
    }
  }
  return o;
}

TEST(StepwiseJump, PassesEqualTheBruteForcePairFormulas) {
  for (const PairKernel pair : {PairKernel::mean_h, PairKernel::kernel_average}) {
    const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 1};
    auto p = jump_state(levels);
    test::perturb(p, jump_domain(), levels.eta, 0.2, 5);  // disorder, so nothing cancels
    for (auto& v : p.v) v = Vec<2>::Zero();               // no viscosity (not in the oracle)
    Simulation<2> sim(std::move(p), jump_domain(), jump_scheme(1.5, pair));
    const Oracle o = brute_force(sim.particles(), sim.n_real(), jump_domain().box, pair);
    double drho = 0.0, da = 0.0, a_scale = 0.0;
    Vec<2> force = Vec<2>::Zero();
    const auto& q = sim.particles();
    for (std::size_t i = 0; i < sim.n_real(); ++i) {
      drho = std::max(drho, std::abs(q.rho[i] / o.rho[i] - 1.0));
      da = std::max(da, (q.a[i] - o.a[i]).norm());
      a_scale = std::max(a_scale, o.a[i].norm());
      force += q.m[i] * q.a[i];
    }
    const std::string what = std::string(to_string(pair));
    EXPECT_TRUE(close_abs(drho, 0.0, 1e-12, ("density vs brute force, " + what).c_str()));
    EXPECT_TRUE(
        close_abs(da / a_scale, 0.0, 1e-11, ("acceleration vs brute force, " + what).c_str()));
    EXPECT_TRUE(close_abs(force.norm() / a_scale, 0.0, 1e-12, ("total force, " + what).c_str()));
  }
}

struct JumpErrors {
  double acceleration = 0.0;      // max |a| rho0 h / P
  double density_at_jump = 0.0;   // max |rho/rho_interior - 1| within 2 h_0 of a jump
  double density_interior = 0.0;  // max |rho/rho_interior - 1| farther away
  double velocity = 0.0;          // max |v| / c after the run
};

// Bounds, set from the measurement below (2D, cubic, eta in {1.2, 1.5, 2.0}, both pair
// kernels; the printed table gives the values) with a margin: a hole or a double-filled column
// at the jump gives |a| rho h / P >= 0.57 or density errors >= 0.18 (level_jump_test).
constexpr double acceleration_bound = 0.5;
constexpr double density_bound = 0.15;
constexpr double velocity_bound = 0.1;  // max |v| / c over 3 sound-crossing times of h_0

TEST(StepwiseJump, UniformStateAtRestStaysAtRest) {
  std::printf(
      "[stepwise jump, 2D, cubic] eta  pair_kernel     max|a|rho h/P  drho at jump"
      "  drho interior  max|v|/c at t = 3 h0/c\n");
  const double c = std::sqrt(gamma_gas * pressure / rho0);
  for (const double eta : {1.2, 1.5, 2.0}) {
    for (const PairKernel pair : {PairKernel::mean_h, PairKernel::kernel_average}) {
      const LevelHierarchy levels{.h0 = eta / 16.0, .eta = eta, .max_level = 1};
      Simulation<2> sim(jump_state(levels), jump_domain(), jump_scheme(eta, pair));
      JumpErrors e;
      const auto& q = sim.particles();
      // The interior density (the lattice sum of the level, the same on both levels).
      double rho_interior = 0.0;
      for (std::size_t i = 0; i < sim.n_real(); ++i) {
        if (distance_to_jump(q.x[i][0]) > 0.4) rho_interior = q.rho[i];
      }
      for (std::size_t i = 0; i < sim.n_real(); ++i) {
        e.acceleration = std::max(e.acceleration, q.a[i].norm() * rho0 * q.h[i] / pressure);
        const double err = std::abs(q.rho[i] / rho_interior - 1.0);
        double& slot =
            distance_to_jump(q.x[i][0]) < 2.0 * levels.h0 ? e.density_at_jump : e.density_interior;
        slot = std::max(slot, err);
      }
      sim.run_until(3.0 * levels.h0 / c);
      for (std::size_t i = 0; i < sim.n_real(); ++i) {
        e.velocity = std::max(e.velocity, sim.particles().v[i].norm() / c);
      }
      std::printf("[stepwise jump, 2D, cubic] %.1f  %-14s  %.3e      %.3e     %.3e      %.3e\n",
                  eta, std::string(to_string(pair)).c_str(), e.acceleration, e.density_at_jump,
                  e.density_interior, e.velocity);
      EXPECT_LT(e.acceleration, acceleration_bound);
      EXPECT_LT(e.density_at_jump, density_bound);
      EXPECT_TRUE(close_abs(e.density_interior, 0.0, 1e-12, "density error away from the jump"));
      EXPECT_LT(e.velocity, velocity_bound);
      EXPECT_TRUE(close_abs(sim.worst_errors().momentum.maxCoeff(), 0.0, 1e-13,
                            "momentum across the jump"));
    }
  }
}

}  // namespace
}  // namespace shockbench::solver
