#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"

#include <shockbench/solver/core/lattice.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<LatticeType, 3> lattice_names{{
    {LatticeType::cubic, "cubic"},
    {LatticeType::close_packed, "close_packed"},
    {LatticeType::body_centred, "body_centred"},
}};
}  // namespace

LatticeType parse_lattice(std::string_view name) {
  return parse_enum("lattice", name, lattice_names);
}

std::string_view to_string(LatticeType type) {
  return enum_name(type, lattice_names);
}

template <int Dim>
double LatticeGeometry<Dim>::mean_spacing() const {
  return std::pow(cell_volume, 1.0 / Dim);
}

template <int Dim>
double LatticeGeometry<Dim>::nearest_neighbour_distance() const {
  if (!uses_parity(type, Dim)) return row_spacing.minCoeff();
  if (type == LatticeType::body_centred) {
    // Lattice vectors in grid units: 2 e_k, and (+-1, ..., +-1).
    return std::min(2.0 * row_spacing.minCoeff(), row_spacing.norm());
  }
  // Parity lattice vectors in grid units: 2 e_k, and e_j +- e_k (j != k).
  double best = 2.0 * row_spacing.minCoeff();
  for (int j = 0; j < Dim; ++j) {
    for (int k = j + 1; k < Dim; ++k) {
      best = std::min(best, std::hypot(row_spacing[j], row_spacing[k]));
    }
  }
  return best;
}

template <int Dim>
Vec<Dim> nominal_row_spacing(LatticeType type, double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw std::invalid_argument("lattice spacing must be finite and > 0 (got "
                                + std::to_string(spacing) + ")");
  }
  Vec<Dim> d = Vec<Dim>::Constant(spacing);
  if constexpr (Dim == 2) {
    if (type == LatticeType::close_packed) {
      const double a = spacing * std::sqrt(2.0 / std::sqrt(3.0));  // a^2 sqrt(3)/2 = spacing^2
      d = Vec<Dim>(0.5 * a, 0.5 * std::sqrt(3.0) * a);
    }
  } else if constexpr (Dim == 3) {
    if (type == LatticeType::close_packed) {
      d = Vec<Dim>::Constant(spacing * std::pow(2.0, -1.0 / 3.0));  // 2 d^3 = spacing^3
    }
  }
  if constexpr (Dim >= 2) {
    if (type == LatticeType::body_centred) {
      // 2^(Dim-1) d^Dim = spacing^Dim: one particle per 2^(Dim-1) grid points.
      d = Vec<Dim>::Constant(spacing * std::pow(2.0, -(Dim - 1.0) / Dim));
    }
  }
  return d;
}

std::size_t rows_for(LatticeType type, int dim, double length, double row_spacing) {
  if (!(length > 0.0) || !(row_spacing > 0.0) || !std::isfinite(length / row_spacing)) {
    throw std::invalid_argument("rows_for: length and row_spacing must be finite and > 0");
  }
  const double ratio = length / row_spacing;
  if (uses_parity(type, dim)) {
    return std::max<std::size_t>(2, 2 * static_cast<std::size_t>(std::llround(0.5 * ratio)));
  }
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(ratio)));
}

template <int Dim>
Lattice<Dim> make_lattice(LatticeType type, const Vec<Dim>& lo, const Vec<Dim>& hi,
                          double spacing) {
  const Vec<Dim> d = nominal_row_spacing<Dim>(type, spacing);
  std::array<std::size_t, Dim> rows{};
  for (int k = 0; k < Dim; ++k) {
    if (!(hi[k] > lo[k])) {
      throw std::invalid_argument("lattice region: hi must exceed lo on axis " + std::to_string(k));
    }
    rows[k] = rows_for(type, Dim, hi[k] - lo[k], d[k]);
  }
  return make_lattice_with_rows<Dim>(type, lo, hi, rows);
}

template <int Dim>
Lattice<Dim> make_lattice_with_rows(LatticeType type, const Vec<Dim>& lo, const Vec<Dim>& hi,
                                    const std::array<std::size_t, Dim>& rows) {
  const bool parity = uses_parity(type, Dim);
  LatticeGeometry<Dim> g;
  g.type = type;
  g.lo = lo;
  g.hi = hi;
  g.rows = rows;
  std::size_t grid_points = 1;
  for (int k = 0; k < Dim; ++k) {
    if (!(hi[k] > lo[k]) || !std::isfinite(hi[k] - lo[k])) {
      throw std::invalid_argument("lattice region: hi must exceed lo on axis " + std::to_string(k));
    }
    if (rows[k] < 1 || (parity && rows[k] % 2 != 0)) {
      throw std::invalid_argument("lattice rows on axis " + std::to_string(k) + " must be "
                                  + (parity ? "even and >= 2" : ">= 1") + " (got "
                                  + std::to_string(rows[k]) + ")");
    }
    g.row_spacing[k] = (hi[k] - lo[k]) / static_cast<double>(rows[k]);
    grid_points *= rows[k];
  }
  g.count = grid_points / grid_points_per_particle(type, Dim);
  g.cell_volume = (hi - lo).prod() / static_cast<double>(g.count);

  Lattice<Dim> lattice;
  lattice.positions.reserve(g.count);
  std::array<std::size_t, Dim> i{};
  for (std::size_t n = 0; n < grid_points; ++n) {
    std::size_t rest = n;
    for (int k = 0; k < Dim; ++k) {
      i[k] = rest % rows[k];
      rest /= rows[k];
    }
    if (!keeps_grid_point<Dim>(type, i)) continue;
    Vec<Dim> x;
    for (int k = 0; k < Dim; ++k) {
      x[k] = lo[k] + (static_cast<double>(i[k]) + 0.5) * g.row_spacing[k];
    }
    lattice.positions.push_back(x);
  }
  lattice.geometry = g;
  return lattice;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                          \
  template struct LatticeGeometry<D>;                                                      \
  template Vec<D> nominal_row_spacing<D>(LatticeType, double);                             \
  template Lattice<D> make_lattice<D>(LatticeType, const Vec<D>&, const Vec<D>&, double);  \
  template Lattice<D> make_lattice_with_rows<D>(LatticeType, const Vec<D>&, const Vec<D>&, \
                                                const std::array<std::size_t, D>&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
