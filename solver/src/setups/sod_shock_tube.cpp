// Sod shock tube with equal-mass particles: the density jump is made by the lattice spacing.
// The construction is documented at SodParams (initial_conditions.hpp).

#include <cmath>
#include <stdexcept>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>

namespace shockbench::solver {
namespace {

void validate(const SodParams& q) {
  require_parameter(q.resolution > 0.0 && std::isfinite(q.resolution), "SodParams.resolution",
                    "finite and > 0", q.resolution);
  require_parameter(q.x_min < q.x_diaphragm, "SodParams.x_min", "< x_diaphragm", q.x_min);
  require_parameter(q.x_diaphragm < q.x_max, "SodParams.x_max", "> x_diaphragm", q.x_max);
  require_parameter(q.rho_left > 0.0, "SodParams.rho_left", "> 0", q.rho_left);
  require_parameter(q.rho_right > 0.0, "SodParams.rho_right", "> 0", q.rho_right);
  require_parameter(q.p_left >= 0.0, "SodParams.p_left", ">= 0", q.p_left);
  require_parameter(q.p_right >= 0.0, "SodParams.p_right", ">= 0", q.p_right);
  require_parameter(std::isfinite(q.v_left), "SodParams.v_left", "finite", q.v_left);
  require_parameter(std::isfinite(q.v_right), "SodParams.v_right", "finite", q.v_right);
  require_parameter(q.gamma > 1.0, "SodParams.gamma", "> 1", q.gamma);
  require_parameter(q.eta > 0.0, "SodParams.eta", "> 0", q.eta);
  require_parameter(q.alpha >= 0.0, "SodParams.alpha", ">= 0", q.alpha);
  require_parameter(q.smoothing_width >= 0.0, "SodParams.smoothing_width", ">= 0",
                    q.smoothing_width);
  const bool even = uses_parity(q.lattice, 2);
  require_parameter(q.transverse_rows >= 1 && (!even || q.transverse_rows % 2 == 0),
                    "SodParams.transverse_rows", even ? "even and >= 2" : ">= 1",
                    q.transverse_rows);
  if (q.x_faces == FaceKind::periodic) {
    throw std::invalid_argument("SodParams.x_faces must be wall or open (got periodic)");
  }
}

// Blend of a left and right value across the diaphragm (sharp if width == 0).
double blend(double left, double right, double x, double x0, double width) {
  if (width == 0.0) return x < x0 ? left : right;
  return right + (left - right) / (1.0 + std::exp((x - x0) / width));
}

}  // namespace

template <int Dim>
InitialConditions<Dim> sod_shock_tube(const SodParams& q) {
  validate(q);
  const LatticeType type = q.lattice;
  const auto cell_factor = static_cast<double>(grid_points_per_particle(type, Dim));
  const double delta_left = 1.0 / q.resolution;
  const double delta_right = delta_left * std::pow(q.rho_left / q.rho_right, 1.0 / Dim);
  const Vec<Dim> d_left = nominal_row_spacing<Dim>(type, delta_left);
  const Vec<Dim> d_right = nominal_row_spacing<Dim>(type, delta_right);

  std::array<std::size_t, Dim> rows_left{};
  std::array<std::size_t, Dim> rows_right{};
  Vec<Dim> lo_left, hi_left, lo_right, hi_right;
  // Transverse: the left width in whole left rows; the right rows spread over the same width.
  double transverse_area_right = 1.0;  // product of right row spacings over axes >= 1
  for (int k = 1; k < Dim; ++k) {
    rows_right[k] = static_cast<std::size_t>(q.transverse_rows);
    rows_left[k] = rows_for(type, Dim, rows_right[k] * d_right[k], d_left[k]);
    const double width = static_cast<double>(rows_left[k]) * d_left[k];
    lo_left[k] = lo_right[k] = -0.5 * width;
    hi_left[k] = hi_right[k] = 0.5 * width;
    transverse_area_right *= width / static_cast<double>(rows_right[k]);
  }
  // x, left: [x_min, x_diaphragm] exactly.
  lo_left[0] = q.x_min;
  hi_left[0] = q.x_diaphragm;
  rows_left[0] = rows_for(type, Dim, q.x_diaphragm - q.x_min, d_left[0]);
  const auto left = make_lattice_with_rows<Dim>(type, lo_left, hi_left, rows_left);
  const double mass = q.rho_left * left.geometry.cell_volume;

  // x, right: the spacing that gives rho_right exactly with this mass.
  const double dx_right = mass / (q.rho_right * cell_factor * transverse_area_right);
  rows_right[0] = rows_for(type, Dim, q.x_max - q.x_diaphragm, dx_right);
  lo_right[0] = q.x_diaphragm;
  hi_right[0] = q.x_diaphragm + static_cast<double>(rows_right[0]) * dx_right;
  const auto right = make_lattice_with_rows<Dim>(type, lo_right, hi_right, rows_right);

  InitialConditions<Dim> ic;
  ic.gamma = q.gamma;
  const double u_left = q.p_left / ((q.gamma - 1.0) * q.rho_left);
  const double u_right = q.p_right / ((q.gamma - 1.0) * q.rho_right);
  ic.particles.reserve(left.positions.size() + right.positions.size());
  append_lattice_particles(ic.particles, left, mass, u_left, q.gamma, q.eta, q.alpha);
  append_lattice_particles(ic.particles, right, mass, u_right, q.gamma, q.eta, q.alpha);
  // Both sides carry the same mass value; rho is each side's lattice density.
  auto& p = ic.particles;
  const double w = q.smoothing_width;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i][0];
    p.v[i][0] = blend(q.v_left, q.v_right, x, q.x_diaphragm, w);
    if (w > 0.0) {
      const double rho = blend(q.rho_left, q.rho_right, x, q.x_diaphragm, w);
      const double pressure = blend(q.p_left, q.p_right, x, q.x_diaphragm, w);
      p.u[i] = pressure / ((q.gamma - 1.0) * rho);
    }
  }
  set_ideal_gas_pressure(p, p.size(), q.gamma);

  std::array<FaceKind, Dim> kinds{};
  kinds.fill(FaceKind::periodic);
  kinds[0] = q.x_faces;
  Vec<Dim> lo = lo_left;
  Vec<Dim> hi = hi_right;
  ic.boundary = BoxFaces<Dim>::with_axes(lo, hi, kinds);
  ic.lattices = {left.geometry, right.geometry};
  return ic;
}

template InitialConditions<1> sod_shock_tube<1>(const SodParams&);
template InitialConditions<2> sod_shock_tube<2>(const SodParams&);
template InitialConditions<3> sod_shock_tube<3>(const SodParams&);

}  // namespace shockbench::solver
