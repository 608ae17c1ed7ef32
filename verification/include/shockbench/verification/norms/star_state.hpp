#pragma once
// The star state of a Riemann problem as the particles have it: the particle means of density,
// pressure and velocity between the left wave's tail and the contact, each against the exact
// star state; and where the right shock stands against its exact position. These are the
// figures a wrong discrete solution cannot hide behind a small L1 norm: a tube whose plateau is
// 5% too dense, or whose shock is late, fails on them at any resolution (docs/method.md,
// "Judging a shock tube").

#include <span>
#include <vector>

#include <shockbench/reference/flow_state.hpp>

namespace shockbench::verification {

struct StarState {
  double rho = 0.0, p = 0.0, u = 0.0;  // particle means in the window
  double rho_exact = 0.0, p_exact = 0.0, u_exact = 0.0;
  double window_lo = 0.0, window_hi = 0.0;  // the window in x
  std::size_t particles = 0;                // in the window
  double shock = 0.0;                       // measured right-shock position
  double shock_exact = 0.0;
  double shock_travel = 0.0;  // exact distance the shock has moved
};

// x, rho, p, u (v_x) and h of the particles, any order; the exact jumps at time t > 0, sorted
// by position. The window is the middle half of the plateau between the left wave's tail and
// the contact (at least 3 mean smoothing lengths from either end); the shock is where the
// density last falls through the mean of the shock's two sides, interpolated in x. The means
// are NaN when no particle lies in the window. Throws std::invalid_argument when the jumps have
// no contact or no right shock, or the sizes differ.
StarState star_state(std::span<const double> x, std::span<const double> rho,
                     std::span<const double> p, std::span<const double> u,
                     std::span<const double> h, const std::vector<reference::Jump>& jumps,
                     double t);

}  // namespace shockbench::verification
