#pragma once
// Operations on a level field that keep the stepwise structure sound (docs/method.md sec. 2):
// dilation (the buffer around flagged cells) and grading (no particle ever interacts with one
// more than one level away, so every jump in h is a factor 2).
//
// Distances are counted in whole coarse cells along every axis (a cube of half-width R cells,
// which contains the ball of radius R * min cell size); periodic axes wrap.

#include <vector>

#include <shockbench/solver/levels/levels.hpp>

namespace shockbench::solver {

// Cells within R cells (along every axis) of a cell with mask[c] true; same indexing as the grid.
template <int Dim>
std::vector<bool> dilate_cells(const LevelGrid<Dim>& grid, const std::vector<bool>& mask,
                               std::size_t radius);

// Smallest R with R * min(cell_size) >= distance (distance >= 0, length).
template <int Dim>
std::size_t cells_for_distance(const LevelGrid<Dim>& grid, double distance);

// For k = K ... 2: every cell within support * h_{k-2} of a level-k cell is raised to at least
// level k - 1. A level-k particle then sits more than support * h_{k-2} (the reach of a
// level-(k-2) particle, and so of the pair) from every particle of level <= k - 2. Never lowers
// a cell. support: kernel support in units of h (> 0).
template <int Dim>
void grade_levels(LevelGrid<Dim>& grid, const LevelHierarchy& levels, double support);

}  // namespace shockbench::solver
