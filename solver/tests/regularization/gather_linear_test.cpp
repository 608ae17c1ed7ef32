// "A linear velocity field survives the gather transfer exactly in the interior": the linearly
// corrected gather reproduces linear fields to round-off on a perturbed, non-lattice old set;
// the Shepard-normalised one only constants (checked to fail here, so the test can fail).
//
// Interior: nodes farther than the largest old reach (plus the perturbation) from every face,
// where the old particles surround the node completely; with open faces (no mirror images).

#include <cmath>
#include <cstdio>
#include <random>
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

template <int Dim>
struct LinearField {
  double value = 0.0;
  Vec<Dim> gradient = Vec<Dim>::Zero();
  double operator()(const Vec<Dim>& x) const { return value + gradient.dot(x); }
};

template <int Dim>
LinearField<Dim> random_linear(std::mt19937& rng, double value, double slope) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  LinearField<Dim> f;
  f.value = value;
  for (int a = 0; a < Dim; ++a) f.gradient[a] = slope * unit(rng);
  return f;
}

struct Errors {
  double v = 0.0;    // max |v_k - v(y_k)| / |v| scale
  double u = 0.0;    // max |u_k / u(y_k) - 1|
  double rho = 0.0;  // max |rho_k / rho(y_k) - 1|
  std::size_t interior = 0;
};

// Old set: a two-level lattice perturbed by 0.35 spacings; rho, v (each component) and u linear
// fields sampled at the old positions (rho uniform when `uniform_density`); m = rho V_lattice.
template <int Dim>
Errors gather_errors(const RegularizationOptions& options, bool uniform_density,
                     std::uint32_t seed) {
  const double cells = Dim == 3 ? 10.0 : 20.0;  // coarse cells per axis
  const LevelHierarchy levels{.h0 = 1.5 / cells, .eta = 1.5, .max_level = 1};
  const auto domain = test::uniform_domain<Dim>(FaceKind::open);
  auto old_grid = make_level_grid(domain.box, levels);
  LevelRegions<Dim> regions;
  regions.boxes.push_back({1, Vec<Dim>::Constant(0.5), Vec<Dim>::Constant(1.0)});
  apply_level_regions(old_grid, regions, levels);
  const auto old_nodes = make_level_nodes<Dim>(old_grid, {});
  auto old = test::particles_on_nodes(old_nodes, levels, 1.0);
  test::perturb(old, domain, levels.eta, 0.35, seed);

  std::mt19937 rng(seed + 1);
  const auto rho = random_linear<Dim>(rng, 2.0, uniform_density ? 0.0 : 0.8);
  const auto u = random_linear<Dim>(rng, 3.0, 1.0);
  std::array<LinearField<Dim>, Dim> v;
  for (auto& component : v) component = random_linear<Dim>(rng, 0.5, 2.0);
  for (std::size_t j = 0; j < old.size(); ++j) {
    old.rho[j] = rho(old.x[j]);
    old.m[j] = old.rho[j] * old_nodes.volume[j];
    old.u[j] = u(old.x[j]);
    for (int a = 0; a < Dim; ++a) old.v[j][a] = v[a](old.x[j]);
  }

  // New lattice: one level, so new nodes sit between the old ones.
  const auto nodes = make_level_nodes<Dim>(make_level_grid(domain.box, levels), {});
  const auto result = regularize(old, old.size(), nodes, levels, domain, options, 0);
  const auto& p = result.particles;
  const double margin = 2.0 * levels.h0 + 0.35 * levels.spacing(0);
  Errors e;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec<Dim>& y = p.x[k];
    if ((y.array() < margin).any() || (y.array() > 1.0 - margin).any()) continue;
    ++e.interior;
    e.rho = std::max(e.rho, std::abs(p.m[k] / (rho(y) * std::pow(levels.spacing(0), Dim)) - 1.0));
    for (int a = 0; a < Dim; ++a) e.v = std::max(e.v, std::abs(p.v[k][a] - v[a](y)) / 4.0);
    e.u = std::max(e.u, std::abs(p.u[k] / u(y) - 1.0));
  }
  return e;
}

RegularizationOptions gather(GatherCorrection correction, GatherVariables variables) {
  RegularizationOptions options;
  options.transfer = TransferKind::gather;
  options.gather_correction = correction;
  options.gather_variables = variables;
  return options;
}

template <int Dim>
void check_linear(std::uint32_t seed) {
  SCOPED_TRACE(Dim);
  // Conservative variables, uniform density: rho and v exact (u is not linear: e - |v|^2/2).
  const auto c = gather_errors<Dim>(gather(GatherCorrection::linear, GatherVariables::conservative),
                                    true, seed);
  ASSERT_GT(c.interior, 0u);
  EXPECT_TRUE(close_abs(c.v, 0.0, 1e-12, "conservative gather: linear v, uniform rho"));
  EXPECT_TRUE(close_abs(c.rho, 0.0, 1e-12, "conservative gather: uniform rho"));
  // Primitive variables: rho, v and u all linear, all exact.
  const auto p =
      gather_errors<Dim>(gather(GatherCorrection::linear, GatherVariables::primitive), false, seed);
  EXPECT_TRUE(close_abs(p.v, 0.0, 1e-12, "primitive gather: linear v, linear rho"));
  EXPECT_TRUE(close_abs(p.u, 0.0, 1e-12, "primitive gather: linear u"));
  EXPECT_TRUE(close_abs(p.rho, 0.0, 1e-12, "primitive gather: linear rho"));
  // Shepard alone is exact for constants only: on the perturbed set a linear v is off.
  const auto s = gather_errors<Dim>(
      gather(GatherCorrection::shepard, GatherVariables::conservative), true, seed);
  EXPECT_GT(s.v, 1e-4);
  std::printf(
      "[gather %dD] interior nodes %zu: linear v error: linear-corrected %.1e, "
      "shepard %.1e\n",
      Dim, c.interior, c.v, s.v);
}

TEST(GatherLinear, OneDimension) {
  check_linear<1>(31);
}
TEST(GatherLinear, TwoDimensions) {
  check_linear<2>(32);
}
TEST(GatherLinear, ThreeDimensions) {
  check_linear<3>(33);
}

// The gather conserves nothing exactly: its drift, measured on the perturbed set with random
// fields, is what the report carries (printed; bounded loosely by the lattice-sum error scale).
TEST(GatherLinear, ReportsItsConservationDrift) {
  const LevelHierarchy levels{.h0 = 1.5 / 16.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<2>(FaceKind::periodic);
  const auto nodes = make_level_nodes<2>(make_level_grid(domain.box, levels), {});
  for (const auto correction :
       {GatherCorrection::none, GatherCorrection::shepard, GatherCorrection::linear}) {
    auto old = test::particles_on_nodes(nodes, levels, 1.0);
    test::perturb(old, domain, levels.eta, 0.25, 41);
    for (std::size_t j = 0; j < old.size(); ++j) old.rho[j] = old.m[j] / nodes.volume[j];
    const auto result = regularize(old, old.size(), nodes, levels, domain,
                                   gather(correction, GatherVariables::conservative), 0);
    const auto& d = result.report.drift;
    std::printf(
        "[gather 2D periodic, perturbed 0.25] %-7s drift: mass %+.2e, momentum %.2e, "
        "energy %+.2e\n",
        std::string(to_string(correction)).c_str(), d.mass, d.momentum.norm(), d.energy);
    EXPECT_LT(std::abs(d.mass), 0.05);
    EXPECT_GT(std::abs(d.mass), 1e-12);  // not conservative: a real drift, not round-off
  }
}

}  // namespace
}  // namespace shockbench::solver
