#pragma once
// The conservation balance of a Simulation over its real particles (simulation.hpp, header
// comment): the boundary impulse I, the net flux through the open faces and the boundary work W
// (those two kept in RunState, which a restart carries), the largest error of the balance so
// far, and the drift of every remap, which moves the reference totals so that the balance keeps
// measuring the integrator and the boundaries alone.

#include <cstddef>
#include <vector>

#include <shockbench/solver/boundaries/boundary_flux.hpp>
#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/stepping/run_state.hpp>

namespace shockbench::solver {

// sum m_i a_i over the first n particles (only boundary pairs leave it nonzero).
template <int Dim>
Vec<Dim> total_force(const ParticleSet<Dim>& p, std::size_t n);
// sum m_i v_i over the first n particles.
template <int Dim>
Vec<Dim> total_momentum(const ParticleSet<Dim>& p, std::size_t n);
// sum m_i (v_i . a_i + du_i/dt) over the first n particles, with v from `velocities` if given:
// the power of the boundary blocks on the reals.
template <int Dim>
double boundary_power(const ParticleSet<Dim>& p, std::size_t n,
                      const std::vector<Vec<Dim>>* velocities);

template <int Dim>
class ConservationLedger {
 public:
  // The reference totals of the balance (the initial state, or a restart's).
  void start(const ConservedTotals<Dim>& initial) { initial_ = initial; }
  // A restart: the impulse so far from the state.
  void resume(const ConservedTotals<Dim>& initial, const RunState& state);
  // A restart: the worst errors, remap drift and counts of the interrupted run.
  void restore(const RunTallies<Dim>& tallies) {
    worst_ = tallies.worst;
    remap_drift_ = tallies.remap_drift;
    remaps_ = tallies.remaps;
    corner_energy_ = tallies.corner_fix_energy;
  }

  // A momentum source of the boundaries (reflections, ghost forces); takes the expression
  // unevaluated, so that I rounds as `I += expression` would.
  template <typename Derived>
  void add_impulse(const Eigen::MatrixBase<Derived>& impulse) {
    impulse_ += impulse;
  }
  // The corner fix changed the reals' totals from before to after: a boundary source.
  void book_corner_fix(const ConservedTotals<Dim>& before, const ConservedTotals<Dim>& after,
                       RunState& state);
  // Particles joined (in) and left (out) through the open faces.
  static void book_flux(const BoundaryFlux<Dim>& in, const BoundaryFlux<Dim>& out, RunState& state);
  // A remap replaced the reals: returns the signed relative change (as conservation_errors),
  // adds its size to remap_drift() and moves the reference totals by it.
  ConservationErrors<Dim> book_remap(const ConservedTotals<Dim>& before,
                                     const ConservedTotals<Dim>& after);
  // After a step: stores I in the state and updates worst() with the balance of `now`; with
  // fluxes, the net flux and W are part of the balance.
  // Decomposed over ranks, `now` is the global totals and `global_impulse` the sum of every
  // rank's impulse() (each rank books the sources on its own particles).
  void track(const ConservedTotals<Dim>& now, RunState& state, bool fluxes,
             const Vec<Dim>* global_impulse = nullptr);
  // A restart over several ranks: the impulse so far is booked on one rank only.
  void clear_impulse() { impulse_ = Vec<Dim>::Zero(); }

  // Net flux F_in - F_out through the open faces so far.
  static ConservedTotals<Dim> net_flux(const RunState& state);

  const ConservedTotals<Dim>& initial() const { return initial_; }
  const ConservationErrors<Dim>& worst() const { return worst_; }
  const ConservationErrors<Dim>& remap_drift() const { return remap_drift_; }
  std::size_t remaps() const { return remaps_; }
  const Vec<Dim>& impulse() const { return impulse_; }
  double corner_fix_energy() const { return corner_energy_; }

 private:
  ConservedTotals<Dim> initial_;
  ConservationErrors<Dim> worst_;
  Vec<Dim> impulse_ = Vec<Dim>::Zero();
  ConservationErrors<Dim> remap_drift_;
  std::size_t remaps_ = 0;
  double corner_energy_ = 0.0;
};

}  // namespace shockbench::solver
