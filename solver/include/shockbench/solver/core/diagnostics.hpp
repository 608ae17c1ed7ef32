#pragma once
// Conservation totals and sanity checks over the real particles [0, n_real) (ghosts excluded).
//
// Totals use compensated (Neumaier) summation, so conservation can be judged to round-off even
// for millions of particles.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

template <int Dim>
struct ConservedTotals {
  double mass = 0.0;                     // sum m
  Vec<Dim> momentum = Vec<Dim>::Zero();  // sum m v
  double kinetic = 0.0;                  // sum m |v|^2 / 2
  double thermal = 0.0;                  // sum m u
  double total() const { return kinetic + thermal; }
};

template <int Dim>
ConservedTotals<Dim> conserved_totals(const ParticleSet<Dim>& particles, std::size_t n_real);

// Signed errors of `now` against `initial`:
//   mass:     (M - M0) / M0
//   momentum: (P - P0) / P_scale, P_scale = sqrt(2 M0 E0) (a momentum scale that is not zero
//             for a gas at rest; 1 if M0 E0 = 0)
//   energy:   (E - E0) / |E0| (absolute if E0 = 0)
template <int Dim>
struct ConservationErrors {
  double mass = 0.0;
  Vec<Dim> momentum = Vec<Dim>::Zero();
  double energy = 0.0;
};

template <int Dim>
ConservationErrors<Dim> conservation_errors(const ConservedTotals<Dim>& initial,
                                            const ConservedTotals<Dim>& now);

// The first bad value found, scanning particles in index order and, per particle, the fields
//   x, v, a, m, rho, u, p, cs, h, dudt, omega, alpha (vector components in order).
// Bad: not finite (NaN, inf) in any of them; m, rho, h <= 0; u, p < 0.
struct InvalidParticle {
  std::size_t index = 0;  // position in the particle set
  std::int64_t id = 0;    // the particle's id
  std::string field;      // e.g. "rho", "v[1]"
  double value = 0.0;
  std::string problem;  // "is not finite", "is not positive", "is negative"
  std::int64_t step = 0;
  double time = 0.0;
  // e.g. "particle id 42 (index 7): rho = nan is not finite at step 120, time 0.0314"
  std::string message() const;
};

class InvalidParticleError : public std::runtime_error {
 public:
  explicit InvalidParticleError(InvalidParticle detail);
  const InvalidParticle& detail() const { return detail_; }

 private:
  InvalidParticle detail_;
};

template <int Dim>
std::optional<InvalidParticle> find_invalid_particle(const ParticleSet<Dim>& particles,
                                                     std::size_t n_real, std::int64_t step,
                                                     double time);

// Throws InvalidParticleError (a std::runtime_error whose what() is InvalidParticle::message())
// for the first bad value; returns normally if there is none.
template <int Dim>
void check_finite_and_positive(const ParticleSet<Dim>& particles, std::size_t n_real,
                               std::int64_t step, double time);

}  // namespace shockbench::solver
