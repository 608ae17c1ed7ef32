#pragma once
// Dynamic refinement of the stepwise levels, evaluated at regularization time (docs/method.md sec.
// 2 item 2): an indicator r_i = h_i |grad f|_i / f_i, f = density or pressure; coarse cells where
// r > r_up go to the finest level K, with a buffer of >= 2 coarse smoothing lengths around them;
// cells where r < r_down are coarsened; cells in between keep their previous level (hysteresis).
// Static regions and grading (level_grading.hpp) are applied on top.

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/levels/levels.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

enum class RefinementField { density, pressure };

// Accepts "density", "pressure"; throws std::invalid_argument naming the allowed names.
RefinementField parse_refinement_field(std::string_view name);
std::string_view to_string(RefinementField field);

struct RefinementCriterion {
  RefinementField field = RefinementField::density;
  double r_up = 0.1;     // refine where r > r_up (dimensionless)
  double r_down = 0.02;  // coarsen where r < r_down; 0 <= r_down <= r_up
  double buffer = 2.0;   // buffer half-width around flagged cells, in units of h_0 (>= 2)

  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
};

// r_i for the real particles [0, n_real), from the neighbour list (rows 0 ... n_real - 1; indices
// may name ghosts, which must carry m, rho and the field). The gradient is the first-order
// corrected SPH gradient
//   grad f_i = B_i^-1 sum_j V_j (f_j - f_i) grad_i W(x_i - x_j, h_i),
//   B_i = sum_j V_j grad_i W_ij (x_j - x_i)^T,  V_j = m_j / rho_j,
// exact for a linear f on any particle arrangement (falls back to the uncorrected sum when B_i
// is near singular, rcond < 1e-8). r_i = 0 where f_i <= 0. Separations use the box's minimum
// image. Throws std::invalid_argument if the list has fewer than n_real rows.
template <int Dim>
std::vector<double> refinement_indicator(const ParticleSet<Dim>& particles, std::size_t n_real,
                                         const NeighbourList& neighbours, const Box<Dim>& box,
                                         KernelType kernel, RefinementField field);

// The largest indicator of the real particles inside each coarse cell (0 for empty cells).
template <int Dim>
std::vector<double> cell_indicator(const LevelGrid<Dim>& grid, const ParticleSet<Dim>& particles,
                                   std::span<const double> indicator);

// The new level field. Per coarse cell c with cell indicator r_c:
//   r_c > r_up            K  (flagged), and every cell within buffer * h_0 of a flagged cell K;
//   r_down <= r_c <= r_up  its level in `previous`;
//   r_c < r_down          0;
// then raised to the static regions, then graded (grade_levels with `support`).
// `previous` fixes the geometry of the result. Throws std::invalid_argument for a bad criterion,
// hierarchy or regions, or if the indicator does not have one value per particle.
template <int Dim>
LevelGrid<Dim> refine_levels(const LevelGrid<Dim>& previous, const ParticleSet<Dim>& particles,
                             std::span<const double> indicator,
                             const RefinementCriterion& criterion, const LevelHierarchy& levels,
                             const LevelRegions<Dim>& static_regions, double support);

}  // namespace shockbench::solver
