#pragma once
// Width of a contact discontinuity in a 1D profile (Sod's shock tube): the distance between the
// points where the particle density, interpolated linearly between neighbouring particles,
// crosses 90% and 10% of the exact jump (rho_right + 0.9 (rho_left - rho_right), then + 0.1),
// searched between the midpoints to the neighbouring waves. Regularization is meant to keep the
// contact sharp (docs/method.md sec. 3); this is the figure that says whether it does.

#include <span>
#include <vector>

#include <shockbench/reference/flow_state.hpp>

namespace shockbench::verification {

struct ContactWidth {
  double width = 0.0;         // x(10%) - x(90%), length; NaN if a crossing is missing
  double centre = 0.0;        // x where the density crosses 50% of the jump
  double x_exact = 0.0;       // the exact contact position
  double mean_h = 0.0;        // mean smoothing length of the particles in the search window
  std::size_t particles = 0;  // in the search window
};

// x and rho of the particles (any order) with their h; jumps sorted by position, one of them a
// contact. Throws std::invalid_argument if there is no contact or the sizes differ.
ContactWidth contact_width(std::span<const double> x, std::span<const double> rho,
                           std::span<const double> h, const std::vector<reference::Jump>& jumps);

}  // namespace shockbench::verification
