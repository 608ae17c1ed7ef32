#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "support/worst_error.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

// Deposit sums to E, total energy E + ambient, total mass rho0 V, deposit centred on the origin
// and largest nearest to it.
template <int Dim>
void expect_sedov_properties(const SedovParams& q) {
  const auto ic = sedov_blast<Dim>(q);
  const auto& p = ic.particles;
  p.check_consistent();
  const double u0 = q.p0 / ((q.gamma - 1) * q.rho0);
  double mass = 0, thermal = 0, deposit = 0;
  Vec<Dim> centre = Vec<Dim>::Zero();
  std::size_t hottest = 0;
  double r_min = INFINITY;
  std::size_t nearest = 0;
  std::array<test::WorstRelativeError, 2> worst{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.m[i];
    thermal += p.m[i] * p.u[i];
    deposit += p.m[i] * (p.u[i] - u0);
    centre += p.m[i] * (p.u[i] - u0) * p.x[i];
    if (p.u[i] > p.u[hottest]) hottest = i;
    if (p.x[i].norm() < r_min) r_min = p.x[i].norm(), nearest = i;
    ASSERT_EQ(p.v[i], Vec<Dim>::Zero());
    ASSERT_GE(p.u[i], u0);
    worst[0].add(p.rho[i], q.rho0, i);                         // density
    worst[1].add(p.p[i], (q.gamma - 1) * q.rho0 * p.u[i], i);  // pressure
  }
  EXPECT_TRUE(close_rel(worst[0].value, worst[0].reference, 1e-12, "density"))
      << "particle " << worst[0].index;
  EXPECT_TRUE(close_rel(worst[1].value, worst[1].reference, 1e-12, "pressure"))
      << "particle " << worst[1].index;
  const double volume = std::pow(2 * q.half_size, Dim);
  EXPECT_TRUE(close_rel(mass, q.rho0 * volume, 1e-12, "total mass"));
  EXPECT_TRUE(close_rel(deposit, q.energy, 1e-12, "deposited energy"));
  EXPECT_TRUE(close_rel(thermal, q.energy + mass * u0, 1e-12, "total energy"));
  for (int k = 0; k < Dim; ++k) {
    EXPECT_TRUE(close_abs(centre[k] / q.energy, 0.0, 1e-12, "centre of the deposit"));
  }
  EXPECT_TRUE(close_abs(p.x[hottest].norm(), r_min, 1e-14, "hottest particle nearest origin"));
  if (q.centre == LatticeCentre::particle_at_origin) {
    EXPECT_EQ(p.x[nearest].norm(), 0.0);
    EXPECT_EQ(hottest, nearest);
  }
  // Several particles share the deposit (h_dep of a few spacings).
  const auto heated = std::count_if(p.u.begin(), p.u.end(), [&](double u) { return u > u0; });
  EXPECT_GT(heated, 1 << Dim);
  for (int k = 0; k < Dim; ++k) {
    EXPECT_EQ(ic.boundary.faces[k][0], q.faces);
    EXPECT_EQ(ic.boundary.box.periodic[k], q.faces == FaceKind::periodic);
    EXPECT_EQ(ic.boundary.box.lo[k], -q.half_size);
  }
}

TEST(SedovBlast, DepositAndTotals1D) {
  expect_sedov_properties<1>({.resolution = 200});
}
TEST(SedovBlast, DepositAndTotals2D) {
  expect_sedov_properties<2>({.resolution = 40});
}
TEST(SedovBlast, DepositAndTotals3D) {
  expect_sedov_properties<3>({.resolution = 16});
}
TEST(SedovBlast, DepositAndTotalsBetweenParticlesWithWalls) {
  expect_sedov_properties<2>({.resolution = 40,
                              .energy = 2.5,
                              .lattice = LatticeType::cubic,
                              .centre = LatticeCentre::origin_between_particles,
                              .faces = FaceKind::wall});
  expect_sedov_properties<3>(
      {.resolution = 16, .p0 = 1e-6, .centre = LatticeCentre::origin_between_particles});
}
TEST(SedovBlast, DepositAndTotalsClosePacked) {
  // The fcc lattice is symmetric about a tetrahedral site only, not about each axis plane; the
  // centre of the deposit is still the origin.
  expect_sedov_properties<2>({.resolution = 40,
                              .gamma = 5.0 / 3.0,
                              .lattice = LatticeType::close_packed,
                              .centre = LatticeCentre::origin_between_particles});
  expect_sedov_properties<3>({.resolution = 16,
                              .deposit_h = 1.5,
                              .lattice = LatticeType::close_packed,
                              .centre = LatticeCentre::origin_between_particles});
}

TEST(SedovBlast, NearestParticlesShareTheDepositEquallyWhenTheOriginIsBetweenThem) {
  const auto ic =
      sedov_blast<3>({.resolution = 16, .centre = LatticeCentre::origin_between_particles});
  std::vector<double> u = ic.particles.u;
  std::sort(u.begin(), u.end(), std::greater<>());
  EXPECT_TRUE(close_rel(u[7], u[0], 1e-13, "eighth hottest equals hottest"));
  EXPECT_LT(u[8], u[0] * (1 - 1e-3));
}

TEST(SedovBlast, RejectsBadParametersNamingThem) {
  const auto message = [](SedovParams q) {
    try {
      sedov_blast<2>(q);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message({.resolution = 0}).find("SedovParams.resolution"), std::string::npos);
  EXPECT_NE(message({.energy = -1}).find("SedovParams.energy"), std::string::npos);
  EXPECT_NE(message({.p0 = -1}).find("SedovParams.p0"), std::string::npos);
  EXPECT_NE(message({.resolution = 8, .deposit_h = 3}).find("SedovParams.deposit_h"),
            std::string::npos);
  EXPECT_NE(message({.faces = FaceKind::open}).find("SedovParams.faces"), std::string::npos);
  EXPECT_NE(message({.lattice = LatticeType::close_packed}).find("particle_at_origin"),
            std::string::npos);
}

}  // namespace
}  // namespace shockbench::solver
