#include <cmath>

#include <shockbench/solver/boundaries/corner_fix.hpp>
#include <shockbench/solver/core/parameter_check.hpp>

namespace shockbench::solver {

double entropy_function(double p, double rho, double gamma) {
  return p / std::pow(rho, gamma);
}

template <int Dim>
CornerFixReport apply_corner_fix(ParticleSet<Dim>& particles, std::size_t n_real,
                                 const Vec<Dim>& corner, double reference_entropy, double gamma,
                                 const CornerFixOptions& options) {
  CornerFixReport report;
  if (!options.enabled) return report;
  require_parameter(reference_entropy > 0.0 && std::isfinite(reference_entropy),
                    "corner fix reference entropy p/rho^gamma", "finite and > 0",
                    reference_entropy);
  require_parameter(gamma > 1.0 && std::isfinite(gamma), "corner fix gamma", "finite and > 1",
                    gamma);
  require_parameter(options.radius > 0.0 && std::isfinite(options.radius),
                    "CornerFixOptions.radius", "finite and > 0 (in units of h)", options.radius);
  const double enthalpy_factor = gamma / (gamma - 1.0);
  for (std::size_t i = 0; i < n_real; ++i) {
    const double reach = options.radius * particles.h[i];
    if ((particles.x[i] - corner).squaredNorm() >= reach * reach) continue;
    double rho = particles.rho[i];
    double p = particles.p[i];
    if (!(rho > 0.0) || !(p > 0.0)) continue;
    const Vec<Dim> v = particles.v[i];
    const double total_enthalpy = 0.5 * v.squaredNorm() + enthalpy_factor * p / rho;
    if (options.mode == CornerFixMode::density) {
      rho = std::pow(p / reference_entropy, 1.0 / gamma);
    } else {
      p = reference_entropy * std::pow(rho, gamma);
    }
    particles.rho[i] = rho;
    particles.p[i] = p;
    particles.u[i] = p / ((gamma - 1.0) * rho);
    particles.cs[i] = std::sqrt(gamma * p / rho);
    const double kinetic = total_enthalpy - enthalpy_factor * p / rho;
    const double speed = v.norm();
    if (kinetic > 0.0 && speed > 0.0) {
      particles.v[i] = v * (std::sqrt(2.0 * kinetic) / speed);
    } else {
      particles.v[i] = Vec<Dim>::Zero();
      if (kinetic != 0.0) ++report.clamped;
    }
    ++report.reset;
  }
  return report;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                           \
  template CornerFixReport apply_corner_fix<D>(ParticleSet<D>&, std::size_t, const Vec<D>&, \
                                               double, double, const CornerFixOptions&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
