// The time step on two approaching particles, computed by hand.

#include <cmath>

#include "hydro/force_loops.hpp"
#include "support/hydro_fixtures.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/hydro/time_step.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_rel;
using namespace shockbench::solver::testing;

// 1D, particles at x = 0 and x = h (q = 1), equal m, h, u, approaching at relative speed 1.
// Fixed h, Omega = 1. By hand: rho = m sigma/h (f(0) + f(1)) = (2/3)(1 + 1/4) m/h,
// P = (gamma - 1) rho u, c = sqrt(gamma P/rho), dW/dr(h, h) = (2/3) f'(1)/h^2 = -0.5/h^2,
// w = v_12 . x_hat_12 = -1, v_sig = 2c + beta; Monaghan 1992 viscosity with
// mu = h (v_12 . x_12)/(h^2 + eps h^2) = -1/(1 + eps), Pi = (-alpha c mu + beta mu^2)/rho;
// |a| = m |2 P/rho^2 + Pi| |dW/dr| (both momentum forms agree here).
struct Pair {
  double m = 1.0, h = 0.5, u;
  ParticleSet<1> p;
  Scheme s;
  explicit Pair(double u_) : u(u_) {
    p.resize(2);
    p.x[0] = Vec<1>(0.0);
    p.x[1] = Vec<1>(h);
    p.v[0] = Vec<1>(0.5);
    p.v[1] = Vec<1>(-0.5);
    for (std::size_t i = 0; i < 2; ++i) {
      p.a[i].setZero();
      p.m[i] = m;
      p.h[i] = h;
      p.u[i] = u;
      p.rho[i] = (2.0 / 3.0) * 1.25 * m / h;
      p.omega[i] = 1.0;
    }
    s.smoothing = SmoothingMode::fixed;
  }
  TimeStep run() {
    apply_equation_of_state(p, IdealGas{s.gamma}, 0, 2);
    const Box<1> box = unit_box<1>(false);
    const NeighbourList list = brute_force_neighbours(p, box, Cubic1::support);
    ForceWorkspace<1> work;
    force_loop<Cubic1, 1>(p, 2, list, box, s, work);
    return time_step(p, 2, work.v_sig, s);
  }
  double rho() const { return (2.0 / 3.0) * 1.25 * m / h; }
  double c() const { return std::sqrt(s.gamma * (s.gamma - 1.0) * u); }
  double acceleration() const {
    const double P = (s.gamma - 1.0) * rho() * u;
    const double mu = -1.0 / (1.0 + s.epsilon);
    const double pi = (-s.alpha * c() * mu + s.beta * mu * mu) / rho();
    return m * std::abs(2.0 * P / (rho() * rho()) + pi) * 0.5 / (h * h);
  }
};

TEST(TimeStep, CourantLimitedPairMatchesHandValue) {
  Pair pair(4.0);  // hot gas: the signal speed limits
  const TimeStep dt = pair.run();
  const double courant = pair.s.cfl * pair.h / (2.0 * pair.c() + pair.s.beta);
  const double force = pair.s.force_factor * std::sqrt(pair.h / pair.acceleration());
  EXPECT_TRUE(close_rel(dt.courant_dt, courant, 1e-14, "Courant dt"));
  EXPECT_TRUE(close_rel(dt.force_dt, force, 1e-14, "force dt"));
  ASSERT_LT(courant, force);
  EXPECT_EQ(dt.limiter, TimeStepCriterion::courant);
  EXPECT_EQ(dt.dt, dt.courant_dt);
  EXPECT_TRUE(close_rel(pair.p.a[0][0], -pair.acceleration(), 1e-14, "a of particle 0"));
}

TEST(TimeStep, ForceLimitedPairMatchesHandValue) {
  Pair pair(4.0);
  pair.s.cfl = 0.9;
  pair.s.force_factor = 0.05;
  pair.s.momentum = MomentumForm::monaghan92;
  const TimeStep dt = pair.run();
  const double force = pair.s.force_factor * std::sqrt(pair.h / pair.acceleration());
  EXPECT_EQ(dt.limiter, TimeStepCriterion::force);
  EXPECT_TRUE(close_rel(dt.dt, force, 1e-14, "force dt"));
  EXPECT_EQ(to_string(dt.limiter), "force");
}

TEST(TimeStep, RecedingPairUsesTheSoundSpeedsOnly) {
  Pair pair(1.0);
  pair.p.v[0] = Vec<1>(-0.5);
  pair.p.v[1] = Vec<1>(0.5);
  pair.s.viscosity = ViscosityForm::signal_velocity;
  const TimeStep dt = pair.run();
  EXPECT_TRUE(close_rel(dt.courant_dt, pair.s.cfl * pair.h / (2.0 * pair.c()), 1e-14,
                        "Courant dt, receding"));
}

TEST(TimeStep, IsolatedParticleFallsBackOnItsSoundSpeed) {
  Pair pair(1.0);
  pair.p.x[1] = Vec<1>(10.0);  // out of range
  const TimeStep dt = pair.run();
  EXPECT_TRUE(close_rel(dt.courant_dt, pair.s.cfl * pair.h / pair.c(), 1e-14, "isolated"));
  EXPECT_TRUE(std::isinf(dt.force_dt));
}

}  // namespace
}  // namespace shockbench::solver
