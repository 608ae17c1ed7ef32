#include <algorithm>
#include <cmath>

#include <shockbench/solver/stepping/conservation_ledger.hpp>

namespace shockbench::solver {

template <int Dim>
Vec<Dim> total_force(const ParticleSet<Dim>& p, std::size_t n) {
  Vec<Dim> f = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < n; ++i) f += p.m[i] * p.a[i];
  return f;
}

template <int Dim>
Vec<Dim> total_momentum(const ParticleSet<Dim>& p, std::size_t n) {
  Vec<Dim> q = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < n; ++i) q += p.m[i] * p.v[i];
  return q;
}

template <int Dim>
double boundary_power(const ParticleSet<Dim>& p, std::size_t n,
                      const std::vector<Vec<Dim>>* velocities) {
  double power = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<Dim>& v = velocities ? (*velocities)[i] : p.v[i];
    power += p.m[i] * (v.dot(p.a[i]) + p.dudt[i]);
  }
  return power;
}

template <int Dim>
void ConservationLedger<Dim>::resume(const ConservedTotals<Dim>& initial, const RunState& state) {
  initial_ = initial;
  for (int k = 0; k < Dim; ++k) impulse_[k] = state.boundary_impulse[k];
}

template <int Dim>
void ConservationLedger<Dim>::book_corner_fix(const ConservedTotals<Dim>& before,
                                              const ConservedTotals<Dim>& after, RunState& state) {
  const double change = after.total() - before.total();
  corner_energy_ += change;
  state.boundary_work += change;
  impulse_ += after.momentum - before.momentum;  // the fix rescales speeds: a boundary source
}

template <int Dim>
void ConservationLedger<Dim>::book_flux(const BoundaryFlux<Dim>& in, const BoundaryFlux<Dim>& out,
                                        RunState& state) {
  state.net_mass += in.totals.mass - out.totals.mass;
  state.net_kinetic += in.totals.kinetic - out.totals.kinetic;
  state.net_thermal += in.totals.thermal - out.totals.thermal;
  for (int k = 0; k < Dim; ++k) {
    state.net_momentum[k] += in.totals.momentum[k] - out.totals.momentum[k];
  }
}

template <int Dim>
ConservationErrors<Dim> ConservationLedger<Dim>::book_remap(const ConservedTotals<Dim>& before,
                                                            const ConservedTotals<Dim>& after) {
  const ConservationErrors<Dim> change = conservation_errors(before, after);
  // The reference moves by the remap's change, so that worst_ measures the integrator alone
  // (the remap's part is in remap_drift_).
  initial_.mass += after.mass - before.mass;
  initial_.momentum += after.momentum - before.momentum;
  initial_.kinetic += after.kinetic - before.kinetic;
  initial_.thermal += after.thermal - before.thermal;
  remap_drift_.mass += std::abs(change.mass);
  remap_drift_.energy += std::abs(change.energy);
  for (int k = 0; k < Dim; ++k) remap_drift_.momentum[k] += std::abs(change.momentum[k]);
  ++remaps_;
  return change;
}

template <int Dim>
ConservedTotals<Dim> ConservationLedger<Dim>::net_flux(const RunState& state) {
  ConservedTotals<Dim> f;
  f.mass = state.net_mass;
  f.kinetic = state.net_kinetic;
  f.thermal = state.net_thermal;
  for (int k = 0; k < Dim; ++k) f.momentum[k] = state.net_momentum[k];
  return f;
}

template <int Dim>
void ConservationLedger<Dim>::track(const ConservedTotals<Dim>& totals, RunState& state,
                                    bool fluxes, const Vec<Dim>* global_impulse) {
  const Vec<Dim> impulse = global_impulse != nullptr ? *global_impulse : impulse_;
  for (int k = 0; k < Dim; ++k) state.boundary_impulse[k] = impulse[k];
  ConservedTotals<Dim> now = totals;
  now.momentum -= impulse;  // the balance P - P0 - I
  if (fluxes) {
    const ConservedTotals<Dim> f = net_flux(state);
    now.mass -= f.mass;
    now.momentum -= f.momentum;
    now.kinetic -= f.kinetic + state.boundary_work;
    now.thermal -= f.thermal;
  }
  const ConservationErrors<Dim> e = conservation_errors(initial_, now);
  worst_.mass = std::max(worst_.mass, std::abs(e.mass));
  worst_.energy = std::max(worst_.energy, std::abs(e.energy));
  for (int k = 0; k < Dim; ++k) {
    worst_.momentum[k] = std::max(worst_.momentum[k], std::abs(e.momentum[k]));
  }
}

#define SHOCKBENCH_INSTANTIATE(D)                                                                 \
  template Vec<D> total_force(const ParticleSet<D>&, std::size_t);                                \
  template Vec<D> total_momentum(const ParticleSet<D>&, std::size_t);                             \
  template double boundary_power(const ParticleSet<D>&, std::size_t, const std::vector<Vec<D>>*); \
  template class ConservationLedger<D>;
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
