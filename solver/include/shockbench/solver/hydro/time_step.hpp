#pragma once
// The global time step: the minimum over active particles of
//   Courant   cfl h_i / v_sig,i      v_sig,i = max(c_i, max_j v_sig,ij), v_sig,ij = c_i + c_j
//                                    - beta min(w_ij, 0)  (Monaghan 1997; Price 2012 sec. 4)
//   force     force_factor sqrt(h_i / |a_i|)                (Monaghan 1992)
// v_sig,i comes from the force pass (ForceWorkspace::v_sig), a_i from the particle set.

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string_view>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>

namespace shockbench::solver {

enum class TimeStepCriterion { courant, force };

inline std::string_view to_string(TimeStepCriterion c) {
  return c == TimeStepCriterion::courant ? "courant" : "force";
}

struct TimeStep {
  double dt = std::numeric_limits<double>::infinity();     // min(courant_dt, force_dt)
  TimeStepCriterion limiter = TimeStepCriterion::courant;  // which criterion set dt
  std::size_t particle = 0;                                // and for which particle
  double courant_dt = std::numeric_limits<double>::infinity();
  double force_dt = std::numeric_limits<double>::infinity();
};

// The two criteria for one particle, given its signal velocity.
struct ParticleStep {
  double courant, force;
};
template <int Dim>
ParticleStep particle_step(const ParticleSet<Dim>& p, std::size_t i, double v_sig,
                           const Scheme& s) {
  return {s.cfl * p.h[i] / v_sig,
          s.force_factor * std::sqrt(p.h[i] / p.a[i].norm())};  // +inf for a = 0
}

template <int Dim>
TimeStep time_step(const ParticleSet<Dim>& p, std::size_t n_active, std::span<const double> v_sig,
                   const Scheme& s) {
  if (v_sig.size() < n_active || p.size() < n_active) {
    throw std::invalid_argument("time_step: v_sig must hold every active particle");
  }
  TimeStep out;
  std::size_t courant_particle = 0, force_particle = 0;
  for (std::size_t i = 0; i < n_active; ++i) {
    const ParticleStep step = particle_step(p, i, v_sig[i], s);
    if (step.courant < out.courant_dt) {
      out.courant_dt = step.courant;
      courant_particle = i;
    }
    if (step.force < out.force_dt) {
      out.force_dt = step.force;
      force_particle = i;
    }
  }
  if (out.force_dt < out.courant_dt) {
    out.dt = out.force_dt;
    out.limiter = TimeStepCriterion::force;
    out.particle = force_particle;
  } else {
    out.dt = out.courant_dt;
    out.limiter = TimeStepCriterion::courant;
    out.particle = courant_particle;
  }
  return out;
}

}  // namespace shockbench::solver
