// The flow metrics on particles painted with known states: a lattice carrying the exact oblique
// shock of reference::ObliqueShock (the wedge metrics must recover beta and the plateau), and the
// density grid and its L1 difference on analytic fields.

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/testing/close_to.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;
namespace ref = shockbench::reference;

// A cubic lattice on [0, 2] x [0, 1] outside the body, with rho(x), p(x) from `state`.
template <typename State>
sv::ParticleSet<2> painted(const FlowGeometry& g, State state) {
  const auto lattice = sv::make_lattice<2>(sv::LatticeType::cubic, sv::Vec<2>(0, 0),
                                           sv::Vec<2>(g.length, g.height), g.spacing);
  sv::ParticleSet<2> p;
  for (const auto& x : lattice.positions) {
    if (!g.bodies.empty() && sv::inside(g.bodies[0], x)) continue;
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    const auto [rho, pressure] = state(x);
    p.rho[i] = rho;
    p.p[i] = pressure;
    p.m[i] = rho * lattice.geometry.cell_volume;
    p.h[i] = 1.2 * g.spacing;
  }
  return p;
}

FlowGeometry wedge_geometry(double theta_deg) {
  FlowGeometry g;
  g.problem = "wedge";
  g.theta_deg = theta_deg;
  g.spacing = 0.01;
  g.h0 = 0.012;
  const double t = std::tan(ref::radians(theta_deg));
  g.bodies = {
      sv::Body{"ramp", {sv::Vec<2>(3, 2.75 * t), sv::Vec<2>(0.25, 0), sv::Vec<2>(-1, 0)}, false}};
  return g;
}

// The exact attached shock, sharp, painted on the lattice: the fitted angle is within the
// binning's resolution (a spacing over the fitted height, ~0.1 deg) and the plateau exact.
TEST(WedgeMetrics, RecoverThePaintedObliqueShock) {
  for (double theta_deg : {10.0, 20.0, 30.0}) {
    const FlowGeometry g = wedge_geometry(theta_deg);
    const ref::ObliqueShock os(g.mach, g.gamma);
    const double beta = os.beta_from_theta(ref::radians(theta_deg));
    const auto behind = os.state_from_beta(beta);
    const auto p = painted(g, [&](const sv::Vec<2>& x) {
      const bool shocked = x[0] > g.x_ramp + x[1] / std::tan(beta);
      return std::pair{shocked ? g.rho1 * behind.rho2_rho1 : g.rho1,
                       shocked ? g.p1 * behind.p2_p1 : g.p1};
    });
    const auto m = wedge_metrics(g, p, p.size());
    const std::string what = "theta " + std::to_string(theta_deg);
    EXPECT_FALSE(m["detached"].get<bool>());
    EXPECT_TRUE(
        testing::close_abs(m["beta_deg"].get<double>(), ref::degrees(beta), 0.15, what + " beta"));
    EXPECT_TRUE(testing::close_abs(m["p2_p1_error"].get<double>(), 0.0, 1e-12, what + " p2/p1"));
    EXPECT_TRUE(
        testing::close_abs(m["rho2_rho1_error"].get<double>(), 0.0, 1e-12, what + " rho2/rho1"));
    EXPECT_GT(m["plateau_particles"].get<std::size_t>(), 100u);
  }
}

// M = 2, theta = 25 deg is past theta_max = 22.97 deg (NACA 1135 chart 2): detached, with the
// stand-off of a painted normal shock at x = 0.15, 0.1 ahead of the ramp.
TEST(WedgeMetrics, DetachedShockReportsTheStandOff) {
  FlowGeometry g = wedge_geometry(25.0);
  g.mach = 2.0;
  const double rho2 = g.rho1 * ref::normal_shock(2.0).rho2_rho1;
  const auto p = painted(g, [&](const sv::Vec<2>& x) {
    return std::pair{x[0] > 0.15 ? rho2 : g.rho1, 1.0};
  });
  const auto m = wedge_metrics(g, p, p.size());
  EXPECT_TRUE(m["detached"].get<bool>());
  EXPECT_FALSE(m.contains("beta_deg"));
  EXPECT_TRUE(testing::close_abs(m["standoff"].get<double>(), 0.1, 0.01, "stand-off"));
}

// A linear density sampled on the grid is exact (Shepard interpolation reproduces constants and,
// on a symmetric lattice away from the edges, linear fields); cells inside the body are NaN;
// the L1 difference of two grids is the mean |difference|.
TEST(DensityGrid, InterpolatesAndComparesCellByCell) {
  FlowGeometry g = wedge_geometry(20.0);
  const auto p = painted(g, [](const sv::Vec<2>& x) { return std::pair{1.0 + x[0], 1.0}; });
  const DensityGrid a = density_grid(p, p.size(), g.bodies, 40, 20, 0.0, 2.0, 0.0, 1.0);
  ASSERT_EQ(a.rho.size(), 800u);
  // Cell (x 1.525, y 0.175) lies below the ramp (0.44 there): inside the body.
  EXPECT_TRUE(std::isnan(a.rho[3 * 40 + 30]));
  // Cell (x 0.525, y 0.775) in the interior.
  EXPECT_TRUE(testing::close_rel(a.rho[15 * 40 + 10], 1.525, 1e-3, "interior cell"));
  DensityGrid b = a;
  for (double& v : b.rho) v += 0.25;
  EXPECT_TRUE(testing::close_rel(grid_l1_difference(a, b), 0.25, 1e-12, "L1 of a shift"));
  const auto path = std::filesystem::temp_directory_path() / "shockbench_density_grid_test.csv";
  write_density_grid(path, a);
  const DensityGrid c = read_density_grid(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(testing::close_abs(grid_l1_difference(a, c), 0.0, 1e-8, "written and read back"));
  DensityGrid d = a;
  d.nx = 20;
  EXPECT_THROW(grid_l1_difference(a, d), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::verification
