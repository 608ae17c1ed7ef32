// "A uniform state at rest with a level jump through it stays at rest: the spurious acceleration
// and density error at the jump, measured as functions of eta" (docs/method.md sec. 2, harness
// test).
//
// 2D, periodic box 2 x 0.75 in units where Delta_0 = 1/16: level 0 for x < 1, level 1 for x >= 1
// (jumps at x = 1 and x = 0 = 2), nodes from the level lattices, m = rho0 V, P = 1 everywhere.
// A minimal SPH pass written out here (brute-force neighbours within 2 max(h_i, h_j)):
//   rho_i = sum_j m_j W_ij (self included),
//   a_i   = -sum_j m_j (P/rho_i^2 + P/rho_j^2) grad_i W_ij,
// with the symmetric pair kernels of level_pair.hpp: W_ij = W(h_ij), h_ij = (h_i + h_j)/2, and
// W_ij = [W(h_i) + W(h_j)]/2. Reported: max_i |a_i| rho0 h_i / P and max_i |rho_i / rho0 - 1| near
// the jump (within 2 h_0) and away from it (the lattice-sum error of the kernel). The bounds are
// loose on purpose: they pass the intact interface and fail a hole or a double fill, which the
// test builds and checks as well.

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_pair.hpp>
#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

constexpr double rho0 = 1.0;
constexpr double pressure = 1.0;

struct JumpErrors {
  double acceleration = 0.0;      // max |a| rho0 h / P
  double density_at_jump = 0.0;   // max |rho/rho0 - 1| within 2 h_0 of a jump
  double density_interior = 0.0;  // the same farther away
};

Box<2> jump_box() {
  Box<2> box;
  box.lo = Vec<2>(0.0, 0.0);
  box.hi = Vec<2>(2.0, 0.75);
  box.periodic = {true, true};
  return box;
}

double distance_to_jump(double x) {
  return std::min({std::abs(x - 1.0), x, 2.0 - x});
}

JumpErrors measure(const ParticleSet<2>& p, const Box<2>& box, double h0, PairSmoothing smoothing) {
  using K = Kernel<CubicSpline, 2>;
  const auto neighbours = brute_force_neighbours(p, box, K::support);
  std::vector<double> rho(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    rho[i] = p.m[i] * K::W(0.0, p.h[i]);
    for (const std::uint32_t j : neighbours.of(i)) {
      const double r = box.separation(p.x[i], p.x[j]).norm();
      rho[i] += p.m[j] * pair_kernel<K>(smoothing, r, p.h[i], p.h[j]).w;
    }
  }
  JumpErrors e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec<2> a = Vec<2>::Zero();
    for (const std::uint32_t j : neighbours.of(i)) {
      const Vec<2> d = box.separation(p.x[i], p.x[j]);
      const double r = d.norm();
      const double dwdr = pair_kernel<K>(smoothing, r, p.h[i], p.h[j]).dwdr;
      a -= p.m[j] * (pressure / (rho[i] * rho[i]) + pressure / (rho[j] * rho[j])) * dwdr / r * d;
    }
    e.acceleration = std::max(e.acceleration, a.norm() * rho0 * p.h[i] / pressure);
    const double density_error = std::abs(rho[i] / rho0 - 1.0);
    double& slot = distance_to_jump(p.x[i][0]) < 2.0 * h0 ? e.density_at_jump : e.density_interior;
    slot = std::max(slot, density_error);
  }
  return e;
}

// Nodes of the two-level structure, optionally edited (hole, double fill), as particles at rest.
ParticleSet<2> jump_particles(const LevelHierarchy& levels,
                              const std::function<void(LevelNodes<2>&)>& edit = {}) {
  auto grid = make_level_grid(jump_box(), levels);
  LevelRegions<2> regions;
  regions.boxes.push_back({1, Vec<2>(1.0, 0.0), Vec<2>(2.0, 0.75)});
  apply_level_regions(grid, regions, levels);
  auto nodes = make_level_nodes<2>(grid, {});
  if (edit) edit(nodes);
  return test::particles_on_nodes(nodes, levels, rho0);
}

// Loose bounds: above the intact interface (measured: |a| rho h / P <= 0.26, density error
// <= 0.093 for eta in {1.2, 1.5, 2.0} and both pair kernels) and below a broken one (a missing
// fine row: |a| >= 0.57 and density error >= 0.18; a double-filled coarse column: density error
// >= 0.53, but |a| only 0.25-0.40, so the density bound is the one that catches it).
constexpr double acceleration_bound = 0.5;
constexpr double density_bound = 0.15;

TEST(LevelJump, UniformStateAtRestAcrossAJump) {
  std::printf(
      "[level jump, 2D, cubic] eta  smoothing       max|a|rho h/P  density err at jump"
      "  interior\n");
  for (const double eta : {1.2, 1.5, 2.0}) {
    const LevelHierarchy levels{.h0 = eta / 16.0, .eta = eta, .max_level = 1};
    const auto p = jump_particles(levels);
    for (const auto smoothing : {PairSmoothing::mean_h, PairSmoothing::kernel_average}) {
      const JumpErrors e = measure(p, jump_box(), levels.h0, smoothing);
      std::printf("[level jump, 2D, cubic] %.1f  %-14s  %.3e      %.3e            %.3e\n", eta,
                  std::string(to_string(smoothing)).c_str(), e.acceleration, e.density_at_jump,
                  e.density_interior);
      EXPECT_LT(e.acceleration, acceleration_bound);
      EXPECT_LT(e.density_at_jump, density_bound);
    }
  }
}

// Without a jump the same pass gives exactly no acceleration (lattice symmetry): the check of
// the measurement itself.
TEST(LevelJump, NoJumpNoAcceleration) {
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 1};
  const auto p = test::particles_on_nodes(
      make_level_nodes<2>(make_level_grid(jump_box(), levels), {}), levels, rho0);
  const JumpErrors e = measure(p, jump_box(), levels.h0, PairSmoothing::mean_h);
  EXPECT_TRUE(close_abs(e.acceleration, 0.0, 1e-12, "max |a| rho h / P without a jump"));
}

// A broken interface must fail the bounds: a missing row of fine nodes, or the coarse nodes of
// the first coarse column filled on top of its fine ones.
TEST(LevelJump, TheBoundsCatchAHoleAndADoubleFill) {
  for (const double eta : {1.2, 1.5, 2.0}) {
    const LevelHierarchy levels{.h0 = eta / 16.0, .eta = eta, .max_level = 1};
    const double d0 = levels.spacing(0);
    const double d1 = levels.spacing(1);
    const auto hole = jump_particles(levels, [&](LevelNodes<2>& nodes) {
      LevelNodes<2> kept;
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (nodes.x[i][0] > 1.0 && nodes.x[i][0] < 1.0 + d1) continue;
        kept.x.push_back(nodes.x[i]);
        kept.level.push_back(nodes.level[i]);
        kept.volume.push_back(nodes.volume[i]);
      }
      nodes = kept;
    });
    const auto doubled = jump_particles(levels, [&](LevelNodes<2>& nodes) {
      for (double y = 0.5 * d0; y < 0.75; y += d0) {
        nodes.x.push_back(Vec<2>(1.0 + 0.5 * d0, y));
        nodes.level.push_back(0);
        nodes.volume.push_back(d0 * d0);
      }
    });
    for (const auto smoothing : {PairSmoothing::mean_h, PairSmoothing::kernel_average}) {
      const JumpErrors h = measure(hole, jump_box(), levels.h0, smoothing);
      const JumpErrors d = measure(doubled, jump_box(), levels.h0, smoothing);
      std::printf(
          "[level jump, broken] eta %.1f %-14s hole: |a| %.3f drho %.3f; double fill: "
          "|a| %.3f drho %.3f\n",
          eta, std::string(to_string(smoothing)).c_str(), h.acceleration, h.density_at_jump,
          d.acceleration, d.density_at_jump);
      EXPECT_GT(h.acceleration, acceleration_bound);
      EXPECT_GT(h.density_at_jump, density_bound);
      EXPECT_GT(d.density_at_jump, density_bound);
    }
  }
}

}  // namespace
}  // namespace shockbench::solver
