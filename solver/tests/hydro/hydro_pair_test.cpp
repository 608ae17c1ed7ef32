// The pair physics on two particles: antisymmetry (momentum), energy conservation of the exact
// rates, viscosity acting only on approaching pairs and only heating, and hand-computed values.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <shockbench/solver/hydro/hydro_pair.hpp>
#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

template <typename F>
void for_each_formulation(F&& f) {
  using M = MomentumForm;
  using V = ViscosityForm;
  f.template operator()<Formulation<M::grad_h, V::alpha_beta, false>>();
  f.template operator()<Formulation<M::grad_h, V::alpha_beta, true>>();
  f.template operator()<Formulation<M::grad_h, V::signal_velocity, false>>();
  f.template operator()<Formulation<M::grad_h, V::signal_velocity, true>>();
  f.template operator()<Formulation<M::monaghan92, V::alpha_beta, false>>();
  f.template operator()<Formulation<M::monaghan92, V::alpha_beta, true>>();
  f.template operator()<Formulation<M::monaghan92, V::signal_velocity, false>>();
  f.template operator()<Formulation<M::monaghan92, V::signal_velocity, true>>();
}

template <typename K, int Dim>
ForceSource<Dim> source(const Vec<Dim>& x, const Vec<Dim>& v, double m, double rho, double h,
                        double p, double omega, double scale, bool grad_h, double gamma = 1.4) {
  ForceSource<Dim> s;
  s.x = x;
  s.v = v;
  s.side.m = m;
  s.side.rho = rho;
  s.side.h = h;
  s.side.h_inv = 1.0 / h;
  s.side.grad_norm = K::sigma / std::pow(h, Dim + 1);
  s.side.p = p;
  s.side.u = p / ((gamma - 1.0) * rho);
  s.side.c = std::sqrt(gamma * p / rho);
  s.side.pressure_term = p / ((grad_h ? omega : 1.0) * rho * rho);
  s.side.visc_scale = scale;
  return s;
}

template <int Dim>
void check_random_pairs() {
  using K = Kernel<CubicSpline, Dim>;
  std::mt19937_64 rng(42 + Dim);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for_each_formulation([&]<typename Form>() {
    const bool grad_h = Form::momentum == MomentumForm::grad_h;
    const PairCoefficients c{1.0, 2.0, 0.01, 1.0};
    for (int trial = 0; trial < 200; ++trial) {
      Vec<Dim> xa, xb, va, vb;
      for (int k = 0; k < Dim; ++k) {
        xa[k] = u(rng);
        xb[k] = xa[k] + 0.3 * (u(rng) - 0.5);
        va[k] = u(rng) - 0.5;
        vb[k] = u(rng) - 0.5;
      }
      const double ha = 0.15 + 0.1 * u(rng), hb = 0.15 + 0.1 * u(rng);
      const auto a = source<K, Dim>(xa, va, 0.5 + u(rng), 1.0 + u(rng), ha, 0.5 + u(rng),
                                    0.8 + 0.4 * u(rng), u(rng), grad_h);
      const auto b = source<K, Dim>(xb, vb, 0.5 + u(rng), 1.0 + u(rng), hb, 0.5 + u(rng),
                                    0.8 + 0.4 * u(rng), u(rng), grad_h);
      const Vec<Dim> x_ab = xa - xb;
      const Vec<Dim> x_ba = xb - xa;
      const auto ab = force_pair<K, Form, Dim>(a, b, x_ab, x_ab.squaredNorm(), c);
      const auto ba = force_pair<K, Form, Dim>(b, a, x_ba, x_ba.squaredNorm(), c);
      const Vec<Dim> momentum = a.side.m * ab.dv_dt + b.side.m * ba.dv_dt;
      const double scale = a.side.m * ab.dv_dt.norm() + b.side.m * ba.dv_dt.norm();
      ASSERT_LE(momentum.norm(), 1e-15 * scale + 1e-300) << "momentum, trial " << trial;
      const double energy =
          a.side.m * (a.v.dot(ab.dv_dt) + ab.du_dt) + b.side.m * (b.v.dot(ba.dv_dt) + ba.du_dt);
      const double energy_scale = a.side.m * (std::abs(a.v.dot(ab.dv_dt)) + std::abs(ab.du_dt))
                                  + b.side.m * (std::abs(b.v.dot(ba.dv_dt)) + std::abs(ba.du_dt));
      ASSERT_LE(std::abs(energy), 1e-14 * energy_scale + 1e-300) << "energy, trial " << trial;
      ASSERT_EQ(ab.v_sig, ba.v_sig) << "signal speed must be symmetric";
    }
  });
}

TEST(HydroPair, AntisymmetricAndEnergyConservingForEveryFormulation) {
  check_random_pairs<1>();
  check_random_pairs<2>();
  check_random_pairs<3>();
}

TEST(HydroPair, ViscosityActsOnlyOnApproachingPairsAndHeats) {
  using K = Kernel<CubicSpline, 3>;
  const Vec<3> xa(0.0, 0.0, 0.0), xb(0.2, 0.05, -0.03);
  const Vec<3> x_ab = xa - xb;
  const PairCoefficients with{1.0, 2.0, 0.01, 0.0};
  const PairCoefficients without{0.0, 0.0, 0.01, 0.0};
  for (double sign : {+1.0, -1.0}) {
    // sign +1: b moves towards a (approaching); -1: receding.
    const Vec<3> vb = sign * (-x_ab.normalized() * -0.7);
    const auto a = source<K, 3>(xa, Vec<3>::Zero(), 1.0, 1.0, 0.2, 1.0, 1.0, 1.0, true);
    const auto b = source<K, 3>(xb, vb, 1.0, 1.2, 0.22, 0.8, 1.0, 1.0, true);
    for_each_formulation([&]<typename Form>() {
      if constexpr (!Form::conduction) {
        const auto on = force_pair<K, Form, 3>(a, b, x_ab, x_ab.squaredNorm(), with);
        const auto off = force_pair<K, Form, 3>(a, b, x_ab, x_ab.squaredNorm(), without);
        const Vec<3> viscous = on.dv_dt - off.dv_dt;
        const double heating = on.du_dt - off.du_dt;
        if (sign > 0) {
          EXPECT_GT(heating, 0.0) << "approaching pairs are heated";
          EXPECT_GT(viscous.dot(x_ab), 0.0) << "viscosity pushes a away from b";
        } else {
          // Zero up to the round-off of evaluating the rest of the pair twice (FMA contraction).
          EXPECT_LE(std::abs(heating), 1e-13 * std::abs(on.du_dt)) << "receding: no viscosity";
          EXPECT_LE(viscous.norm(), 1e-13 * on.dv_dt.norm());
        }
      }
    });
  }
}

TEST(Viscosity, HandComputedValues) {
  // Monaghan 1992 with v_ij.x_ij = -1, r^2 = 1, h = c = rho = 1, alpha = 1, beta = 2, eps = 0.01:
  // mu = -1/1.01, Pi = 1/1.01 + 2/1.01^2.
  EXPECT_TRUE(close_rel(alpha_beta_viscosity(-1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.01),
                        1.0 / 1.01 + 2.0 / (1.01 * 1.01), 1e-15, "alpha-beta Pi"));
  EXPECT_EQ(alpha_beta_viscosity(+1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.01), 0.0);
  // Signal velocity: w = -0.5, c_i = c_j = 1, beta = 2: v_sig = 3; Pi = -1/2 * 3 * (-0.5) / 2.
  EXPECT_EQ(signal_speed(1.0, 1.0, -0.5, 2.0), 3.0);
  EXPECT_EQ(signal_speed(1.0, 1.5, +0.5, 2.0), 2.5);
  EXPECT_TRUE(close_rel(signal_velocity_viscosity(-0.5, 1.0, 1.0, 2.0, 1.0, 2.0), 0.375, 1e-15,
                        "signal-velocity Pi"));
  EXPECT_EQ(signal_velocity_viscosity(0.5, 1.0, 1.0, 2.0, 1.0, 2.0), 0.0);
  // Price 2008: alpha_u sqrt(|P_i - P_j|/rho_bar)/rho_bar = sqrt(0.5/2)/2.
  EXPECT_TRUE(close_rel(conductivity(1.0, 1.5, 2.0, 1.0), 0.25, 1e-15, "conductivity"));
}

TEST(HydroPair, HandComputedPressureForceOnTwoParticles) {
  // 1D, r = h = 1 (q = 1): dW/dr = (2/3) f'(1)/h^2 = -0.5; P = 1, rho = 1, Omega = 1, m = 1, at
  // rest: both forms give dv_a/dt = -m (2 P/rho^2) dW/dr x_hat_ab = -1 (away from b, at +1).
  using K = Kernel<CubicSpline, 1>;
  const Vec<1> xa(0.0), xb(1.0);
  const auto a = source<K, 1>(xa, Vec<1>::Zero(), 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, true);
  const auto b = source<K, 1>(xb, Vec<1>::Zero(), 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, true);
  for_each_formulation([&]<typename Form>() {
    const auto rates = force_pair<K, Form, 1>(a, b, xa - xb, 1.0, PairCoefficients{});
    EXPECT_TRUE(close_abs(rates.dv_dt[0], -1.0, 1e-15, "dv/dt"));
    EXPECT_EQ(rates.du_dt, 0.0);
    EXPECT_TRUE(close_rel(rates.v_sig, 2.0 * std::sqrt(1.4), 1e-15, "v_sig at rest"));
  });
}

}  // namespace
}  // namespace shockbench::solver
