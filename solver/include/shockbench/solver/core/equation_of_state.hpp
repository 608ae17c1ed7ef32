#pragma once
// Ideal-gas equation of state: P = (gamma - 1) rho u, c = sqrt(gamma P / rho). Units are those of
// the particle fields (any consistent set): rho mass/volume, u energy/mass, P energy/volume.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

struct IdealGas {
  double gamma = 1.4;  // adiabatic index, > 1 (checked by Scheme::validate)

  double pressure(double rho, double u) const { return (gamma - 1.0) * rho * u; }
  double sound_speed(double rho, double p) const { return std::sqrt(gamma * p / rho); }
  // Specific internal energy that gives pressure p at density rho.
  double internal_energy(double rho, double p) const { return p / ((gamma - 1.0) * rho); }
};

// Sets p and cs from rho and u for particles [begin, end): call it for every particle the force
// loop will read (active particles and ghosts) after their density is known.
template <int Dim>
void apply_equation_of_state(ParticleSet<Dim>& particles, const IdealGas& gas, std::size_t begin,
                             std::size_t end) {
  const auto n = static_cast<std::ptrdiff_t>(end);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = static_cast<std::ptrdiff_t>(begin); i < n; ++i) {
    const double p = gas.pressure(particles.rho[i], particles.u[i]);
    particles.p[i] = p;
    particles.cs[i] = gas.sound_speed(particles.rho[i], p);
  }
}

// The same for the listed particles (individual time steps).
template <int Dim>
void apply_equation_of_state(ParticleSet<Dim>& particles, const IdealGas& gas,
                             std::span<const std::uint32_t> only) {
  const auto n = static_cast<std::ptrdiff_t>(only.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::size_t i = only[std::size_t(k)];
    const double p = gas.pressure(particles.rho[i], particles.u[i]);
    particles.p[i] = p;
    particles.cs[i] = gas.sound_speed(particles.rho[i], p);
  }
}

}  // namespace shockbench::solver
