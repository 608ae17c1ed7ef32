// Sedov-Taylor blast: cold uniform gas plus a kernel-weighted thermal deposit at the origin.
// The construction is documented at SedovParams (initial_conditions.hpp).

#include <cmath>
#include <stdexcept>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>

namespace shockbench::solver {
namespace {

void validate(const SedovParams& q) {
  require_parameter(q.resolution > 0.0 && std::isfinite(q.resolution), "SedovParams.resolution",
                    "finite and > 0", q.resolution);
  require_parameter(q.half_size > 0.0 && std::isfinite(q.half_size), "SedovParams.half_size",
                    "finite and > 0", q.half_size);
  require_parameter(q.rho0 > 0.0, "SedovParams.rho0", "> 0", q.rho0);
  require_parameter(q.p0 >= 0.0 && std::isfinite(q.p0), "SedovParams.p0", ">= 0", q.p0);
  require_parameter(q.energy > 0.0 && std::isfinite(q.energy), "SedovParams.energy", "> 0",
                    q.energy);
  require_parameter(q.gamma > 1.0, "SedovParams.gamma", "> 1", q.gamma);
  require_parameter(q.eta > 0.0, "SedovParams.eta", "> 0", q.eta);
  require_parameter(q.alpha >= 0.0, "SedovParams.alpha", ">= 0", q.alpha);
  require_parameter(q.deposit_h > 0.0, "SedovParams.deposit_h", "> 0", q.deposit_h);
  if (q.faces == FaceKind::open) {
    throw std::invalid_argument("SedovParams.faces must be periodic or wall (got open)");
  }
}

}  // namespace

template <int Dim>
InitialConditions<Dim> sedov_blast(const SedovParams& q) {
  validate(q);
  using K = Kernel<CubicSpline, Dim>;
  const auto lattice =
      make_centred_lattice<Dim>(q.lattice, q.half_size, 1.0 / q.resolution, q.centre);
  const double mass = q.rho0 * lattice.geometry.cell_volume;
  const double u0 = q.p0 / ((q.gamma - 1.0) * q.rho0);
  const double h_dep = q.deposit_h * lattice.geometry.mean_spacing();
  require_parameter(K::support * h_dep < q.half_size, "SedovParams.deposit_h",
                    "such that the deposit support 2 h_dep stays inside the box", q.deposit_h);

  InitialConditions<Dim> ic;
  ic.gamma = q.gamma;
  append_lattice_particles(ic.particles, lattice, mass, u0, q.gamma, q.eta, q.alpha);
  auto& p = ic.particles;
  // Deposit weights, normalised so that sum_i m (u_i - u0) = E.
  double weight_sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) weight_sum += K::W(p.x[i].norm(), h_dep);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double w = K::W(p.x[i].norm(), h_dep);
    if (w > 0.0) p.u[i] = u0 + q.energy * w / (mass * weight_sum);
  }
  set_ideal_gas_pressure(p, p.size(), q.gamma);

  std::array<FaceKind, Dim> kinds{};
  kinds.fill(q.faces);
  ic.boundary = BoxFaces<Dim>::with_axes(lattice.geometry.lo, lattice.geometry.hi, kinds);
  ic.lattices = {lattice.geometry};
  return ic;
}

template InitialConditions<1> sedov_blast<1>(const SedovParams&);
template InitialConditions<2> sedov_blast<2>(const SedovParams&);
template InitialConditions<3> sedov_blast<3>(const SedovParams&);

}  // namespace shockbench::solver
