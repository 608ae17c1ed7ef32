// Shared pieces of the initial conditions: filling a lattice with particles, the ideal-gas
// pressure, and lattices centred on the origin.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>

namespace shockbench::solver {

template <int Dim>
void append_lattice_particles(ParticleSet<Dim>& particles, const Lattice<Dim>& lattice, double mass,
                              double u, double gamma, double eta, double alpha) {
  const std::size_t first = particles.size();
  const std::size_t n = lattice.positions.size();
  const double rho = mass / lattice.geometry.cell_volume;
  const double h = eta * lattice.geometry.mean_spacing();
  particles.resize(first + n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = first + k;
    particles.x[i] = lattice.positions[k];
    particles.v[i].setZero();
    particles.m[i] = mass;
    particles.rho[i] = rho;
    particles.u[i] = u;
    particles.h[i] = h;
    particles.alpha[i] = alpha;
    particles.omega[i] = 1.0;
    particles.id[i] = static_cast<std::int64_t>(i);
    particles.level[i] = 0;
    particles.p[i] = (gamma - 1.0) * rho * u;
    particles.cs[i] = std::sqrt(gamma * (gamma - 1.0) * u);
  }
}

template <int Dim>
void set_ideal_gas_pressure(ParticleSet<Dim>& particles, std::size_t n, double gamma) {
  for (std::size_t i = 0; i < n; ++i) {
    particles.p[i] = (gamma - 1.0) * particles.rho[i] * particles.u[i];
    particles.cs[i] = std::sqrt(gamma * (gamma - 1.0) * particles.u[i]);
  }
}

template <int Dim>
Lattice<Dim> make_centred_lattice(LatticeType type, double half_size, double spacing,
                                  LatticeCentre centre) {
  require_parameter(half_size > 0.0 && std::isfinite(half_size), "half_size", "finite and > 0",
                    half_size);
  require_parameter(spacing > 0.0 && spacing < 2.0 * half_size, "lattice spacing (1/resolution)",
                    "> 0 and below the box length", spacing);
  const bool odd = centre == LatticeCentre::particle_at_origin;
  if (odd && uses_parity(type, Dim)) {
    throw std::invalid_argument(
        "centre particle_at_origin needs a cubic lattice (close-packed lattices have even row "
        "counts; use origin_between_particles)");
  }
  const Vec<Dim> d = nominal_row_spacing<Dim>(type, spacing);
  std::array<std::size_t, Dim> rows{};
  for (int k = 0; k < Dim; ++k) {
    const double ratio = 2.0 * half_size / d[k];
    if (odd) {
      rows[k] = 2 * static_cast<std::size_t>(std::max(0LL, std::llround(0.5 * (ratio - 1.0)))) + 1;
    } else {
      rows[k] = 2 * static_cast<std::size_t>(std::max(1LL, std::llround(0.5 * ratio)));
    }
  }
  auto lattice = make_lattice_with_rows<Dim>(type, Vec<Dim>::Constant(-half_size),
                                             Vec<Dim>::Constant(half_size), rows);
  // Positions from the grid index relative to the centre, (i - (n - 1)/2) d: exactly symmetric
  // about the origin (x and -x both on the lattice), and exactly 0 at the centre.
  const Vec<Dim>& spacing_k = lattice.geometry.row_spacing;
  for (auto& x : lattice.positions) {
    for (int k = 0; k < Dim; ++k) {
      const double i = std::round((x[k] + half_size) / spacing_k[k] - 0.5);
      x[k] = (i - 0.5 * static_cast<double>(rows[k] - 1)) * spacing_k[k];
    }
  }
  return lattice;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                               \
  template void append_lattice_particles<D>(ParticleSet<D>&, const Lattice<D>&, double, double, \
                                            double, double, double);                            \
  template void set_ideal_gas_pressure<D>(ParticleSet<D>&, std::size_t, double);                \
  template Lattice<D> make_centred_lattice<D>(LatticeType, double, double, LatticeCentre);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
