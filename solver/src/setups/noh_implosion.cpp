// Noh implosion: cold uniform gas streaming radially inward at constant speed.
// The construction and the valid region are documented at NohParams (initial_conditions.hpp).

#include <algorithm>
#include <cmath>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>

namespace shockbench::solver {
namespace {

void validate(const NohParams& q) {
  require_parameter(q.resolution > 0.0 && std::isfinite(q.resolution), "NohParams.resolution",
                    "finite and > 0", q.resolution);
  require_parameter(q.half_size > 0.0 && std::isfinite(q.half_size), "NohParams.half_size",
                    "finite and > 0", q.half_size);
  require_parameter(q.rho0 > 0.0, "NohParams.rho0", "> 0", q.rho0);
  require_parameter(q.speed > 0.0 && std::isfinite(q.speed), "NohParams.speed", "> 0", q.speed);
  require_parameter(q.p0 >= 0.0 && std::isfinite(q.p0), "NohParams.p0", ">= 0", q.p0);
  require_parameter(q.gamma > 1.0, "NohParams.gamma", "> 1", q.gamma);
  require_parameter(q.eta > 0.0, "NohParams.eta", "> 0", q.eta);
  require_parameter(q.alpha >= 0.0, "NohParams.alpha", ">= 0", q.alpha);
}

}  // namespace

template <int Dim>
InitialConditions<Dim> noh_implosion(const NohParams& q) {
  validate(q);
  const auto lattice =
      make_centred_lattice<Dim>(q.lattice, q.half_size, 1.0 / q.resolution, q.centre);
  const double mass = q.rho0 * lattice.geometry.cell_volume;
  const double u0 = q.p0 / ((q.gamma - 1.0) * q.rho0);

  InitialConditions<Dim> ic;
  ic.gamma = q.gamma;
  append_lattice_particles(ic.particles, lattice, mass, u0, q.gamma, q.eta, q.alpha);
  auto& p = ic.particles;
  // A particle at the origin (particle_at_origin) has no inward direction: it stays at rest.
  const double at_origin = 1e-9 * lattice.geometry.mean_spacing();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.x[i].norm();
    if (r > at_origin) p.v[i] = -q.speed / r * p.x[i];
  }

  std::array<FaceKind, Dim> kinds{};
  kinds.fill(FaceKind::open);
  ic.boundary = BoxFaces<Dim>::with_axes(lattice.geometry.lo, lattice.geometry.hi, kinds);
  ic.lattices = {lattice.geometry};
  return ic;
}

double noh_valid_radius(const NohParams& q, double t, double support) {
  validate(q);
  require_parameter(t >= 0.0, "t", ">= 0", t);
  require_parameter(support > 0.0, "support", "> 0", support);
  return std::max(0.0, q.half_size - q.speed * t - support * q.eta / q.resolution);
}

template InitialConditions<1> noh_implosion<1>(const NohParams&);
template InitialConditions<2> noh_implosion<2>(const NohParams&);
template InitialConditions<3> noh_implosion<3>(const NohParams&);

}  // namespace shockbench::solver
