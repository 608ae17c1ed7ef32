#pragma once
// The two integrators of a Simulation over its real particles, with one force evaluation per
// step each. The caller passes what they call back into: reflect() (walls and bodies, returning
// the count) and evaluate(eval_time, dt_since_previous) (lists, densities, forces at the current
// positions). Both book the boundaries' impulse and, with open faces, their work.

#include <cstddef>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/stepping/conservation_ledger.hpp>
#include <shockbench/solver/stepping/integrator_scratch.hpp>
#include <shockbench/solver/stepping/run_state.hpp>

namespace shockbench::solver {

// What one integrator step acts on: the first n particles (the reals), and where it books.
template <int Dim>
struct IntegratorView {
  ParticleSet<Dim>& particles;
  // The real (owned) particles: a reference, because a rebuild inside the evaluation may move
  // particles between ranks (with the scratch columns), so the loops after it read it again.
  const std::size_t& n;
  const Scheme& scheme;
  ConservationLedger<Dim>& ledger;
  double& boundary_work;  // W of the energy balance (RunState)
  bool open;              // open faces: W is measured
};

// Leapfrog kick-drift-kick from `time` over dt; the evaluation sees the positions at time + dt.
template <int Dim, typename Reflect, typename Evaluate>
void kick_drift_kick(const IntegratorView<Dim>& s, IntegratorScratch<Dim>& scratch, double time,
                     double dt, StepReport& report, Reflect&& reflect, Evaluate&& evaluate) {
  std::size_t n = s.n;
  auto& p = s.particles;
  auto& v0 = scratch.v0;
  auto& u0 = scratch.u0;
  v0.resize(n);
  u0.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] += 0.5 * dt * p.a[i];  // opening half-kick
    u0[i] = p.u[i] + 0.5 * dt * p.dudt[i];
    p.x[i] += dt * p.v[i];  // drift
  }
  const Vec<Dim> before = total_momentum(p, n);
  report.reflections = reflect();
  if (report.reflections > 0) s.ledger.add_impulse(total_momentum(p, n) - before);  // may reverse v
  const Vec<Dim> force_old = total_force(p, n);
  const double power_old = s.open ? boundary_power<Dim>(p, n, nullptr) : 0.0;  // at the half-step v
  for (std::size_t i = 0; i < n; ++i) {
    v0[i] = p.v[i];
    p.v[i] += 0.5 * dt * p.a[i];  // predicted, for the viscosity and div v of the evaluation
    p.u[i] = u0[i] + 0.5 * dt * p.dudt[i];
  }
  advance_alpha(p, n, dt, s.scheme);
  evaluate(time + dt, dt);
  n = s.n;
  if (s.open) s.boundary_work += 0.5 * dt * (power_old + boundary_power(p, n, &v0));
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] = v0[i] + 0.5 * dt * p.a[i];  // closing half-kick with the new rates
    p.u[i] = u0[i] + 0.5 * dt * p.dudt[i];
  }
  s.ledger.add_impulse(0.5 * dt * (force_old + total_force(p, n)));
}

// Predictor to the half step, one evaluation there, corrector over the full step from `time`;
// dt_last is the previous step (the evaluation's d(div v)/dt spans the two half steps).
template <int Dim, typename Reflect, typename Evaluate>
void predictor_corrector(const IntegratorView<Dim>& s, IntegratorScratch<Dim>& scratch, double time,
                         double dt, double dt_last, StepReport& report, Reflect&& reflect,
                         Evaluate&& evaluate) {
  std::size_t n = s.n;
  auto& p = s.particles;
  auto& x0 = scratch.x0;
  auto& v0 = scratch.v0;
  auto& u0 = scratch.u0;
  x0.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(n));
  v0.assign(p.v.begin(), p.v.begin() + static_cast<std::ptrdiff_t>(n));
  u0.assign(p.u.begin(), p.u.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t i = 0; i < n; ++i) {  // predictor to the half step with the last rates
    p.x[i] += 0.5 * dt * p.v[i];
    p.v[i] += 0.5 * dt * p.a[i];
    p.u[i] += 0.5 * dt * p.dudt[i];
  }
  // Reflections at the half step only keep the evaluation inside the walls; the corrector
  // below starts again from x0, v0, and the final reflections are the ones that count.
  reflect();
  advance_alpha(p, n, dt, s.scheme);
  evaluate(time + 0.5 * dt, 0.5 * (dt_last + dt));
  n = s.n;
  s.ledger.add_impulse(dt * total_force(p, n));
  if (s.open) s.boundary_work += dt * boundary_power<Dim>(p, n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {  // corrector with the half-step rates
    const Vec<Dim> v_new = v0[i] + dt * p.a[i];
    p.x[i] = x0[i] + 0.5 * dt * (v0[i] + v_new);
    p.v[i] = v_new;
    p.u[i] = u0[i] + dt * p.dudt[i];
  }
  const Vec<Dim> before = total_momentum(p, n);
  report.reflections = reflect();
  if (report.reflections > 0) s.ledger.add_impulse(total_momentum(p, n) - before);
}

}  // namespace shockbench::solver
