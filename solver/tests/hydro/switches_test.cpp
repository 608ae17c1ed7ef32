// Viscosity switches: Balsara's limiter from the density pass's div/curl, Morris-Monaghan decay
// and growth against the exact solution of their linear ODE, and the Cullen-Dehnen update.

#include <cmath>

#include "support/hydro_fixtures.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;
using namespace shockbench::solver::testing;

TEST(Balsara, FactorFormula) {
  EXPECT_EQ(balsara_factor(0.0, 1.0, 1.0, 0.1, 1e-4), 0.0);
  EXPECT_TRUE(close_rel(balsara_factor(-3.0, 0.0, 1.0, 0.1, 1e-4), 3.0 / (3.0 + 1e-3), 1e-15,
                        "pure compression"));
  EXPECT_TRUE(close_rel(balsara_factor(2.0, 1.0, 0.0, 0.1, 1e-4), 2.0 / 3.0, 1e-15, "mixed"));
}

// Balsara's factor on the interior of an open 3D lattice in a linear velocity field.
ParticleSet<3> balsara_after_density(const Eigen::Matrix3d& A, Scheme& s) {
  ParticleSet<3> p = lattice<3>(11, 1.0, s.eta, 1.5);
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = A * p.x[i];
  const Box<3> box = unit_box<3>(false);
  DensityWorkspace<3> work;
  density_until_complete<Cubic3, 3>(p, p.size(), box, s, 1.3 * Cubic3::support, work);
  apply_equation_of_state(p, IdealGas{s.gamma}, 0, p.size());
  update_switches(p, p.size(), 0.0, s);
  return p;
}

bool interior(const Vec<3>& x, double margin) {
  return (x.array() > margin).all() && (x.array() < 1.0 - margin).all();
}

TEST(Balsara, VanishesForPureShearAndTendsToOneForPureCompression) {
  Scheme s;
  s.viscosity_switch = ViscositySwitch::balsara;
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1) = 1.0;
  const ParticleSet<3> sheared = balsara_after_density(shear, s);
  const ParticleSet<3> squeezed = balsara_after_density(-Eigen::Matrix3d::Identity(), s);
  int checked = 0;
  for (std::size_t i = 0; i < sheared.size(); ++i) {
    if (!interior(sheared.x[i], 2.0 * sheared.h[i] + 1.0 / 11)) continue;
    ++checked;
    // |div v| is round-off against |curl v| = 1: f (= alpha_i / alpha) below 1e-12.
    EXPECT_LE(sheared.alpha[i] / s.alpha, 1e-12) << "shear, particle " << i;
    // |curl v| is round-off against |div v| = 3: f = 3/(3 + eps' c/h) up to 1e-12.
    const double eps_term = s.balsara_epsilon * squeezed.cs[i] / squeezed.h[i];
    const double div = std::abs(squeezed.div_v[i]);
    EXPECT_TRUE(close_rel(squeezed.alpha[i] / s.alpha, div / (div + eps_term), 1e-12,
                          "compression Balsara factor"));
    EXPECT_GT(squeezed.alpha[i] / s.alpha, 1.0 - 1e-3);
  }
  EXPECT_GT(checked, 0);
}

// One particle with given div v, c, h for the Morris-Monaghan and Cullen-Dehnen drivers.
ParticleSet<1> one_particle(double div_v, double c, double h, double alpha) {
  ParticleSet<1> p;
  p.resize(1);
  p.div_v[0] = div_v;
  p.curl_v[0] = 0.0;
  p.cs[0] = c;
  p.h[0] = h;
  p.alpha[0] = alpha;
  return p;
}

TEST(MorrisMonaghan, DecaysToAlphaMinInSmoothFlow) {
  Scheme s;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  const double c = 1.2, h = 0.05, tau = h / (s.switch_decay * c);
  ParticleSet<1> p = one_particle(0.0, c, h, s.alpha_max);
  const int steps = 2000;
  const double dt = 10.0 * tau / steps;
  double previous = p.alpha[0];
  for (int k = 0; k < steps; ++k) {
    update_switches(p, 1, dt, s);
    advance_alpha(p, 1, dt, s);
    ASSERT_LT(p.alpha[0], previous);
    previous = p.alpha[0];
  }
  // Forward Euler of dalpha/dt = -(alpha - alpha_min)/tau is exactly (1 - dt/tau)^steps.
  const double expected =
      s.alpha_min + (s.alpha_max - s.alpha_min) * std::pow(1.0 - dt / tau, steps);
  EXPECT_TRUE(close_rel(p.alpha[0], expected, 1e-12, "alpha after 10 tau"));
  EXPECT_LT(p.alpha[0] - s.alpha_min, 1e-4 * (s.alpha_max - s.alpha_min));
}

TEST(MorrisMonaghan, RisesInCompressionToTheSourceDecayBalance) {
  Scheme s;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  const double c = 1.0, h = 0.02, compression = 40.0;  // -div v
  const double decay = s.switch_decay * c / h;         // 1/tau
  ParticleSet<1> p = one_particle(-compression, c, h, s.alpha_min);
  // dalpha/dt = -(alpha - alpha_min)/tau + S (alpha_max - alpha) relaxes to
  // alpha_eq = (alpha_min/tau + S alpha_max)/(1/tau + S) at rate 1/tau + S.
  const double alpha_eq = (s.alpha_min * decay + compression * s.alpha_max) / (decay + compression);
  const double rate = decay + compression;
  const int steps = 4000;
  const double dt = 20.0 / rate / steps;
  double previous = p.alpha[0];
  for (int k = 0; k < steps; ++k) {
    update_switches(p, 1, dt, s);
    advance_alpha(p, 1, dt, s);
    ASSERT_GT(p.alpha[0], previous);
    previous = p.alpha[0];
  }
  const double expected = alpha_eq + (s.alpha_min - alpha_eq) * std::pow(1.0 - dt * rate, steps);
  EXPECT_TRUE(close_rel(p.alpha[0], expected, 1e-12, "alpha in compression"));
  EXPECT_TRUE(close_rel(p.alpha[0], alpha_eq, 1e-8, "alpha at equilibrium"));
}

TEST(CullenDehnen, JumpsToTheLocalValueInAShockAndDecaysAfter) {
  Scheme s;
  s.viscosity_switch = ViscositySwitch::cullen_dehnen;
  s.alpha_min = 0.0;
  const double c = 1.0, h = 0.01, H = 2.0 * h;  // cubic spline support 2h
  // Converging flow that steepens: div v < 0, d(div v)/dt = -2000 => A = 2000 (xi = 1).
  const double A = 2000.0;
  const double alpha_loc = s.alpha_max * H * H * A / (c * c + H * H * A);
  const double raised = cullen_dehnen_alpha(0.05, -10.0, -A, 0.0, c, h, 1e-4, 2.0, s);
  EXPECT_TRUE(close_rel(raised, alpha_loc, 1e-14, "alpha = alpha_loc"));
  // Above alpha_loc it decays towards it with tau = H/(2 sigma c).
  const double dt = 1e-3;
  const double decayed = cullen_dehnen_alpha(1.5, -10.0, -A, 0.0, c, h, dt, 2.0, s);
  EXPECT_TRUE(close_rel(
      decayed, alpha_loc + (1.5 - alpha_loc) * std::exp(-2.0 * s.switch_decay * c * dt / H), 1e-14,
      "decay towards alpha_loc"));
  // Shear-dominated expansion: xi = 0, alpha_loc = 0; decays to alpha_min over many tau.
  double alpha = 1.0;
  for (int k = 0; k < 400; ++k)
    alpha = cullen_dehnen_alpha(alpha, 1.0, -A, 5.0, c, h, 0.01, 2.0, s);
  EXPECT_TRUE(close_abs(alpha, 0.0, 1e-12, "alpha after 40 tau of smooth flow"));
  // Clamped to [alpha_min, alpha_max].
  s.alpha_min = 0.1;
  EXPECT_EQ(cullen_dehnen_alpha(0.0, 1.0, 0.0, 0.0, c, h, 1.0, 2.0, s), 0.1);
}

TEST(CullenDehnen, DensityPassSuppliesTheBackwardDifferenceOfDivV) {
  Scheme s;
  s.viscosity_switch = ViscositySwitch::cullen_dehnen;
  ParticleSet<1> p = lattice<1>(40, 1.0, s.eta, 1.0);
  const Box<1> box = unit_box<1>(false);
  DensityWorkspace<1> work;
  const auto squeeze = [&](double rate) {
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i][0] = -rate * (p.x[i][0] - 0.5);
  };
  squeeze(1.0);
  density_until_complete<Cubic1, 1>(p, p.size(), box, s, 1.3 * Cubic1::support, work);
  const ParticleSet<1> before = p;
  squeeze(3.0);
  const double dt = 0.01;
  density_until_complete<Cubic1, 1>(p, p.size(), box, s, 1.3 * Cubic1::support, work, dt);
  apply_equation_of_state(p, IdealGas{s.gamma}, 0, p.size());
  const std::size_t i = p.size() / 2;
  EXPECT_TRUE(
      close_rel(p.ddiv_v_dt[i], (p.div_v[i] - before.div_v[i]) / dt, 1e-14, "backward difference"));
  EXPECT_TRUE(close_rel(p.ddiv_v_dt[i], -200.0, 1e-9, "(-3 - -1)/0.01 (grad-h div is exact)"));
  p.alpha[i] = s.alpha_min;
  update_switches(p, p.size(), dt, s);
  const double H = 2.0 * p.h[i], a = 200.0;
  EXPECT_TRUE(close_rel(p.alpha[i], s.alpha_max * H * H * a / (p.cs[i] * p.cs[i] + H * H * a), 1e-9,
                        "alpha_loc of the driver"));
}

}  // namespace
}  // namespace shockbench::solver
