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

// v = -speed r_hat everywhere (at rest at the origin), uniform cold gas, open faces.
template <int Dim>
void expect_noh_properties(const NohParams& q) {
  const auto ic = noh_implosion<Dim>(q);
  const auto& p = ic.particles;
  p.check_consistent();
  const double u0 = q.p0 / ((q.gamma - 1) * q.rho0);
  double mass = 0;
  Vec<Dim> momentum = Vec<Dim>::Zero();
  std::size_t at_rest = 0;
  std::array<test::WorstRelativeError, 4> worst{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.m[i];
    momentum += p.m[i] * p.v[i];
    const double r = p.x[i].norm();
    if (r == 0.0) {
      ASSERT_EQ(p.v[i], Vec<Dim>::Zero());
      ++at_rest;
      continue;
    }
    worst[0].add(p.v[i].norm(), q.speed, i);            // |v|
    worst[1].add(p.v[i].dot(p.x[i]) / r, -q.speed, i);  // v . r_hat
    worst[2].add(p.u[i], u0, i);                        // u
    worst[3].add(p.rho[i], q.rho0, i);                  // rho
  }
  EXPECT_TRUE(close_rel(worst[0].value, worst[0].reference, 1e-14, "|v|"))
      << "particle " << worst[0].index;
  EXPECT_TRUE(close_rel(worst[1].value, worst[1].reference, 1e-14, "v . r_hat"))
      << "particle " << worst[1].index;
  EXPECT_TRUE(close_rel(worst[2].value, worst[2].reference, 1e-14, "u"))
      << "particle " << worst[2].index;
  EXPECT_TRUE(close_rel(worst[3].value, worst[3].reference, 1e-12, "rho"))
      << "particle " << worst[3].index;
  EXPECT_EQ(at_rest, q.centre == LatticeCentre::particle_at_origin ? 1u : 0u);
  EXPECT_TRUE(close_rel(mass, q.rho0 * std::pow(2 * q.half_size, Dim), 1e-12, "total mass"));
  for (int k = 0; k < Dim; ++k) {
    EXPECT_TRUE(close_abs(momentum[k] / (mass * q.speed), 0.0, 1e-13, "net momentum"));
    EXPECT_EQ(ic.boundary.faces[k][0], FaceKind::open);
    EXPECT_EQ(ic.boundary.faces[k][1], FaceKind::open);
    EXPECT_FALSE(ic.boundary.box.periodic[k]);
  }
}

TEST(NohImplosion, InflowEverywhere1D) {
  expect_noh_properties<1>({.resolution = 100});
}
TEST(NohImplosion, InflowEverywhere2D) {
  expect_noh_properties<2>({.resolution = 20});
}
TEST(NohImplosion, InflowEverywhere3D) {
  expect_noh_properties<3>({.resolution = 8});
}
TEST(NohImplosion, ParticleAtOriginStaysAtRest) {
  expect_noh_properties<2>(
      {.resolution = 20, .half_size = 1.0, .centre = LatticeCentre::particle_at_origin});
  expect_noh_properties<3>(
      {.resolution = 8, .speed = 2.0, .gamma = 1.4, .centre = LatticeCentre::particle_at_origin});
}
TEST(NohImplosion, ClosePacked) {
  expect_noh_properties<3>({.resolution = 8, .lattice = LatticeType::close_packed});
}

TEST(NohImplosion, ValidRadiusShrinksWithTheInflowFromTheUntreatedEdge) {
  // half_size - speed t - 2 h with h = 1.2 / 50.
  EXPECT_TRUE(close_rel(noh_valid_radius({}, 0.6), 1.5 - 0.6 - 2 * 1.2 / 50, 1e-14, "t = 0.6"));
  EXPECT_EQ(noh_valid_radius({.half_size = 1.0}, 1.2), 0.0);
  EXPECT_THROW(noh_valid_radius({}, -1.0), std::invalid_argument);
}

TEST(NohImplosion, RejectsBadParametersNamingThem) {
  const auto message = [](NohParams q) {
    try {
      noh_implosion<2>(q);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message({.resolution = -5}).find("NohParams.resolution"), std::string::npos);
  EXPECT_NE(message({.speed = 0}).find("NohParams.speed"), std::string::npos);
  EXPECT_NE(message({.gamma = 0.5}).find("NohParams.gamma"), std::string::npos);
  EXPECT_NE(message({.resolution = 0.1}).find("lattice spacing"), std::string::npos);
}

}  // namespace
}  // namespace shockbench::solver
