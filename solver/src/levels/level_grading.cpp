#include <algorithm>
#include <cmath>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/levels/level_grading.hpp>

namespace shockbench::solver {

template <int Dim>
std::vector<bool> dilate_cells(const LevelGrid<Dim>& grid, const std::vector<bool>& mask,
                               std::size_t radius) {
  if (mask.size() != grid.size()) {
    throw std::invalid_argument("dilate_cells: mask size must equal the number of cells");
  }
  // A cube dilation is separable: a 1D dilation along each axis in turn.
  std::vector<bool> current = mask;
  std::vector<bool> next(mask.size());
  for (int a = 0; a < Dim; ++a) {
    const std::size_t n = grid.cells[a];
    const auto r = static_cast<std::ptrdiff_t>(std::min(radius, n));
    for (std::size_t c = 0; c < grid.size(); ++c) {
      if (!current[c]) continue;
      auto coords = grid.coords(c);
      const auto centre = static_cast<std::ptrdiff_t>(coords[a]);
      for (std::ptrdiff_t s = centre - r; s <= centre + r; ++s) {
        std::ptrdiff_t t = s;
        if (grid.periodic[a]) {
          t = ((s % static_cast<std::ptrdiff_t>(n)) + static_cast<std::ptrdiff_t>(n))
              % static_cast<std::ptrdiff_t>(n);
        } else if (s < 0 || s >= static_cast<std::ptrdiff_t>(n)) {
          continue;
        }
        coords[a] = static_cast<std::size_t>(t);
        next[grid.index(coords)] = true;
      }
    }
    current.swap(next);
    std::fill(next.begin(), next.end(), false);
  }
  return current;
}

template <int Dim>
std::size_t cells_for_distance(const LevelGrid<Dim>& grid, double distance) {
  require_parameter(distance >= 0.0 && std::isfinite(distance), "cells_for_distance.distance",
                    "finite and >= 0", distance);
  // The tiny relative slack keeps an exact multiple (e.g. 3 cells) from rounding up to 4.
  return static_cast<std::size_t>(std::ceil(distance / grid.cell_size.minCoeff() * (1 - 1e-12)));
}

template <int Dim>
void grade_levels(LevelGrid<Dim>& grid, const LevelHierarchy& levels, double support) {
  levels.validate();
  require_parameter(support > 0.0 && std::isfinite(support), "grade_levels.support",
                    "finite and > 0", support);
  for (int k = grid.max_level(); k >= 2; --k) {
    std::vector<bool> mask(grid.size());
    for (std::size_t c = 0; c < grid.size(); ++c) mask[c] = grid.level[c] >= k;
    const auto band = dilate_cells(grid, mask, cells_for_distance(grid, support * levels.h(k - 2)));
    for (std::size_t c = 0; c < grid.size(); ++c) {
      if (band[c]) grid.level[c] = std::max(grid.level[c], static_cast<std::uint8_t>(k - 1));
    }
  }
}

#define SHOCKBENCH_INSTANTIATE(D)                                                           \
  template std::vector<bool> dilate_cells<D>(const LevelGrid<D>&, const std::vector<bool>&, \
                                             std::size_t);                                  \
  template std::size_t cells_for_distance<D>(const LevelGrid<D>&, double);                  \
  template void grade_levels<D>(LevelGrid<D>&, const LevelHierarchy&, double);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
