#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"
#include <Eigen/LU>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/levels/level_grading.hpp>
#include <shockbench/solver/levels/refinement.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<RefinementField, 2> field_names{{
    {RefinementField::density, "density"},
    {RefinementField::pressure, "pressure"},
}};
}  // namespace

RefinementField parse_refinement_field(std::string_view name) {
  return parse_enum("refinement field", name, field_names);
}

std::string_view to_string(RefinementField field) {
  return enum_name(field, field_names);
}

void RefinementCriterion::validate() const {
  require_parameter(r_down >= 0.0 && std::isfinite(r_down), "RefinementCriterion.r_down",
                    "finite and >= 0", r_down);
  require_parameter(r_up >= r_down && std::isfinite(r_up), "RefinementCriterion.r_up",
                    "finite and >= r_down", r_up);
  require_parameter(buffer >= 2.0 && std::isfinite(buffer), "RefinementCriterion.buffer",
                    "finite and >= 2 (coarse smoothing lengths)", buffer);
}

template <int Dim>
std::vector<double> refinement_indicator(const ParticleSet<Dim>& p, std::size_t n_real,
                                         const NeighbourList& neighbours, const Box<Dim>& box,
                                         KernelType kernel, RefinementField field) {
  if (neighbours.particles() < n_real || n_real > p.size()) {
    throw std::invalid_argument(
        "refinement_indicator: the neighbour list must have a row for "
        "each of the n_real particles");
  }
  const std::vector<double>& f = field == RefinementField::density ? p.rho : p.p;
  std::vector<double> r(n_real, 0.0);
  with_kernel<Dim>(kernel, [&]<typename K>() {
    using Matrix = Eigen::Matrix<double, Dim, Dim>;
    for (std::size_t i = 0; i < n_real; ++i) {
      if (!(f[i] > 0.0)) continue;
      const double h_inv = 1.0 / p.h[i];
      Vec<Dim> raw = Vec<Dim>::Zero();
      Matrix b = Matrix::Zero();
      for (const std::uint32_t j : neighbours.of(i)) {
        const Vec<Dim> d = box.separation(p.x[i], p.x[j]);  // x_i - x_j
        const double dist = d.norm();
        if (dist == 0.0) continue;
        const double volume = p.m[j] / p.rho[j];
        const Vec<Dim> grad = K::W_and_dWdr(dist, h_inv).dwdr / dist * d;  // grad_i W_ij
        raw += volume * (f[j] - f[i]) * grad;
        b -= volume * grad * d.transpose();  // (x_j - x_i) = -d
      }
      Vec<Dim> gradient = raw;
      const auto lu = b.partialPivLu();
      if (b.allFinite() && lu.rcond() > 1e-8) gradient = lu.solve(raw);
      r[i] = p.h[i] * gradient.norm() / f[i];
    }
  });
  return r;
}

template <int Dim>
std::vector<double> cell_indicator(const LevelGrid<Dim>& grid, const ParticleSet<Dim>& p,
                                   std::span<const double> indicator) {
  if (indicator.size() > p.size()) {
    throw std::invalid_argument("cell_indicator: more indicator values than particles");
  }
  std::vector<double> r(grid.size(), 0.0);
  for (std::size_t i = 0; i < indicator.size(); ++i) {
    if (const auto c = grid.cell_of(p.x[i])) r[*c] = std::max(r[*c], indicator[i]);
  }
  return r;
}

template <int Dim>
LevelGrid<Dim> refine_levels(const LevelGrid<Dim>& previous, const ParticleSet<Dim>& particles,
                             std::span<const double> indicator,
                             const RefinementCriterion& criterion, const LevelHierarchy& levels,
                             const LevelRegions<Dim>& static_regions, double support) {
  criterion.validate();
  levels.validate();
  const auto top = static_cast<std::uint8_t>(levels.max_level);
  const std::vector<double> r = cell_indicator(previous, particles, indicator);

  LevelGrid<Dim> next = previous;
  std::vector<bool> flagged(next.size());
  for (std::size_t c = 0; c < next.size(); ++c) {
    flagged[c] = r[c] > criterion.r_up;
    if (r[c] < criterion.r_down) {
      next.level[c] = 0;
    } else {
      next.level[c] = std::min(previous.level[c], top);
    }
  }
  const auto buffered =
      dilate_cells(next, flagged, cells_for_distance(next, criterion.buffer * levels.h0));
  for (std::size_t c = 0; c < next.size(); ++c) {
    if (buffered[c]) next.level[c] = top;
  }
  apply_level_regions(next, static_regions, levels);
  grade_levels(next, levels, support);
  return next;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                             \
  template std::vector<double> refinement_indicator<D>(const ParticleSet<D>&, std::size_t,    \
                                                       const NeighbourList&, const Box<D>&,   \
                                                       KernelType, RefinementField);          \
  template std::vector<double> cell_indicator<D>(const LevelGrid<D>&, const ParticleSet<D>&,  \
                                                 std::span<const double>);                    \
  template LevelGrid<D> refine_levels<D>(const LevelGrid<D>&, const ParticleSet<D>&,          \
                                         std::span<const double>, const RefinementCriterion&, \
                                         const LevelHierarchy&, const LevelRegions<D>&, double);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
