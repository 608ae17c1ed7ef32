// "Regularizing a particle set that already sits on the lattice changes nothing (to round-off)".
//
// With the normalised scatter this holds for a uniform state because the weights are symmetric
// on the lattice: every particle's normaliser sum_k V_k W(y_k - x_j) is the same lattice sum S,
// so m_k = sum_j m W_kj / S = m. At a wall the node images across the wall complete S (the mirror
// of a cell-centred lattice continues it), which keeps the identity there; without them it fails
// (measured below). It holds for uniform fields only: a non-uniform field on the lattice is
// smoothed by the discrete kernel filter, a Fourier mode by exactly
//   g(kappa) = sum_n W(|n| Delta, h) cos(kappa n Delta) / sum_n W(|n| Delta, h)
// per regularization (1D, checked below against that sum). At a level jump a uniform state is not
// reproduced either: the change is measured and shown to stay within reach of the jump.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <type_traits>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/regularization/regularize.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

constexpr double rho0 = 1.3;
constexpr double u0 = 2.5;

template <int Dim>
ParticleSet<Dim> uniform_on_nodes(const LevelNodes<Dim>& nodes, const LevelHierarchy& levels,
                                  const std::type_identity_t<Vec<Dim>>& v0) {
  auto p = test::particles_on_nodes(nodes, levels, rho0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i] = v0;
    p.u[i] = u0;
    p.alpha[i] = 0.7;
  }
  return p;
}

// Worst change between old and new (same order) of m, u and alpha (relative) and of each v
// component (relative to the sound-speed scale sqrt(u0), since v may be 0).
template <int Dim>
double worst_change(const ParticleSet<Dim>& old, const ParticleSet<Dim>& now) {
  double worst = 0.0;
  for (std::size_t i = 0; i < old.size(); ++i) {
    worst = std::max(worst, std::abs(now.m[i] / old.m[i] - 1.0));
    worst = std::max(worst, std::abs(now.u[i] / old.u[i] - 1.0));
    worst = std::max(worst, std::abs(now.alpha[i] / old.alpha[i] - 1.0));
    worst = std::max(worst, (now.v[i] - old.v[i]).cwiseAbs().maxCoeff() / std::sqrt(u0));
  }
  return std::isfinite(worst) ? worst : INFINITY;
}

template <int Dim>
void check_identity(FaceKind faces, const RegularizationOptions& options, const Vec<Dim>& v0) {
  const LevelHierarchy levels{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<Dim>(faces);
  const auto nodes = make_level_nodes<Dim>(make_level_grid(domain.box, levels), {});
  const auto old = uniform_on_nodes(nodes, levels, v0);
  const auto result = regularize(old, old.size(), nodes, levels, domain, options, 0);
  const auto& p = result.particles;
  ASSERT_EQ(p.size(), old.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.x[i], old.x[i]);
    ASSERT_EQ(p.h[i], old.h[i]);
  }
  EXPECT_TRUE(close_abs(worst_change(old, p), 0.0, 1e-13, "worst relative change of m, v, u"));
}

TEST(RegularizeOnLattice, ScatterKeepsAUniformStatePeriodicAndWalled) {
  for (const FaceKind faces : {FaceKind::periodic, FaceKind::wall}) {
    SCOPED_TRACE(to_string(faces));
    check_identity<1>(faces, {}, Vec<1>(0.4));
    check_identity<2>(faces, {}, Vec<2>(0.4, -0.2));
    check_identity<3>(faces, {}, Vec<3>(0.4, -0.2, 0.1));
  }
}

// The corrected gather reproduces constants wherever it is applied; without mirror images, so
// a velocity normal to a wall is not reflected.
TEST(RegularizeOnLattice, GatherKeepsAUniformState) {
  RegularizationOptions gather;
  gather.transfer = TransferKind::gather;
  gather.mirror_walls = false;
  for (const auto correction : {GatherCorrection::shepard, GatherCorrection::linear}) {
    gather.gather_correction = correction;
    SCOPED_TRACE(to_string(correction));
    check_identity<1>(FaceKind::wall, gather, Vec<1>(0.4));
    check_identity<2>(FaceKind::wall, gather, Vec<2>(0.4, -0.2));
    check_identity<3>(FaceKind::periodic, gather, Vec<3>(0.4, -0.2, 0.1));
  }
  // With mirror images a gas at rest is kept too.
  gather.mirror_walls = true;
  check_identity<2>(FaceKind::wall, gather, Vec<2>::Zero());
}

// Without the node images the normaliser is short near a wall and the masses there change.
TEST(RegularizeOnLattice, WithoutMirrorImagesTheWallRowsChange) {
  const LevelHierarchy levels{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<2>(FaceKind::wall);
  const auto nodes = make_level_nodes<2>(make_level_grid(domain.box, levels), {});
  const auto old = uniform_on_nodes(nodes, levels, Vec<2>::Zero());
  RegularizationOptions options;
  options.mirror_walls = false;
  const auto result = regularize(old, old.size(), nodes, levels, domain, options, 0);
  const double change = worst_change(old, result.particles);
  std::printf("[on lattice, walls without images] worst relative mass change %.3e\n", change);
  EXPECT_GT(change, 1e-3);
  EXPECT_TRUE(close_abs(result.report.drift.mass, 0.0, 1e-13, "still conservative"));
}

// The discrete filter of the cubic spline on a 1D lattice (f written out again here, from
// Monaghan & Lattanzio 1985, so the check does not reuse the library's kernel).
double lattice_filter(double eta, int per_wavelength) {
  const auto f = [](double q) {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) return 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return 0.0;
  };
  double num = 0.0;
  double den = 0.0;
  for (int n = -4; n <= 4; ++n) {
    const double w = f(std::abs(n) / eta);
    num += w * std::cos(2.0 * std::numbers::pi * n / per_wavelength);
    den += w;
  }
  return num / den;
}

TEST(RegularizeOnLattice, ANonUniformFieldIsSmoothedByTheLatticeFilter) {
  for (const double eta : {1.2, 1.5, 2.0}) {
    for (const int per_wavelength : {8, 16, 32}) {
      const int n = 2 * per_wavelength;  // two wavelengths in the periodic box
      const LevelHierarchy levels{.h0 = eta / n, .eta = eta, .max_level = 0};
      const auto domain = test::uniform_domain<1>(FaceKind::periodic);
      const auto nodes = make_level_nodes<1>(make_level_grid(domain.box, levels), {});
      ASSERT_EQ(nodes.size(), static_cast<std::size_t>(n));
      auto old = uniform_on_nodes(nodes, levels, Vec<1>::Zero());
      const double amplitude = 0.1;
      const auto wave = [&](double x) { return amplitude * std::sin(4.0 * std::numbers::pi * x); };
      for (std::size_t i = 0; i < old.size(); ++i) old.v[i][0] = wave(old.x[i][0]);
      const double g = lattice_filter(eta, per_wavelength);
      RegularizationOptions gather;
      gather.transfer = TransferKind::gather;
      for (const auto& options : {RegularizationOptions{}, gather}) {
        const auto result = regularize(old, old.size(), nodes, levels, domain, options, 0);
        double worst = 0.0;
        for (std::size_t i = 0; i < old.size(); ++i) {
          worst = std::max(worst, std::abs(result.particles.v[i][0] - g * old.v[i][0]));
        }
        EXPECT_TRUE(close_abs(worst / amplitude, 0.0, 1e-12, "v_k - g v(x_k), over amplitude"));
      }
      std::printf("[on lattice, 1D] eta %.1f, %2d spacings per wavelength: amplitude x %.6f\n", eta,
                  per_wavelength, g);
    }
  }
}

// A uniform state across a level jump: the scatter changes the masses near the jump (its weights
// are not symmetric there), by how much depends on the transfer kernel (2% for M4', 3-5% for the
// SPH kernel averages, 18-20% for the particle's own kernel), and nowhere beyond the reach of
// either lattice. The gather (shepard or linear) reproduces the uniform state exactly.
TEST(RegularizeOnLattice, AtALevelJumpOnlyTheInterfaceChanges) {
  for (const double eta : {1.2, 1.5, 2.0}) {
    const LevelHierarchy levels{.h0 = eta / 16.0, .eta = eta, .max_level = 1};
    const auto domain = test::uniform_domain<2>(FaceKind::periodic);
    auto grid = make_level_grid(domain.box, levels);
    LevelRegions<2> regions;
    regions.boxes.push_back({1, Vec<2>(0.5, 0.0), Vec<2>(1.0, 1.0)});  // jumps at x = 0.5 and 1
    apply_level_regions(grid, regions, levels);
    const auto nodes = make_level_nodes<2>(grid, {});
    const auto old = uniform_on_nodes(nodes, levels, Vec<2>(0.3, 0.1));
    for (const auto smoothing : {TransferSmoothing::particle, TransferSmoothing::mean_h,
                                 TransferSmoothing::kernel_average, TransferSmoothing::m4prime}) {
      RegularizationOptions options;
      options.smoothing = smoothing;
      const auto result = regularize(old, old.size(), nodes, levels, domain, options, 0);
      double near = 0.0;
      double far = 0.0;
      for (std::size_t i = 0; i < old.size(); ++i) {
        const double x = old.x[i][0];
        const double to_jump = std::min({std::abs(x - 0.5), x, 1.0 - x});
        const double change = std::abs(result.particles.m[i] / old.m[i] - 1.0);
        // Beyond 2 h_0 + 2 h_0 no pair chain reaches across the jump and back.
        double& slot = to_jump < 4.0 * levels.h(0) ? near : far;
        slot = std::max(slot, change);
      }
      std::printf(
          "[on lattice, 2D level jump] eta %.1f, scatter kernel %-14s: worst relative "
          "mass change %.3e at the jump, %.1e elsewhere\n",
          eta, std::string(to_string(smoothing)).c_str(), near, far);
      EXPECT_TRUE(close_abs(far, 0.0, 1e-13, "mass change away from the jump"));
      EXPECT_GT(near, 1e-6);
      if (smoothing == TransferSmoothing::m4prime) {
        // M4' on the coarser spacing of each pair: 0.020 for every eta. On the node's own
        // spacing it was 0.302, and repeated every few steps it flagged the whole Sedov box for
        // refinement.
        EXPECT_LT(near, 0.05) << "M4' across the jump";
      }
      EXPECT_TRUE(close_abs(result.report.drift.mass, 0.0, 1e-13, "mass drift"));
    }
    RegularizationOptions gather;
    gather.transfer = TransferKind::gather;
    const auto result = regularize(old, old.size(), nodes, levels, domain, gather, 0);
    EXPECT_TRUE(close_abs(worst_change(old, result.particles), 0.0, 1e-13,
                          "gather (linear) across the jump: worst change"));
  }
}

}  // namespace
}  // namespace shockbench::solver
