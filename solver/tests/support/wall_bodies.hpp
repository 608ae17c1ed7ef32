#pragma once
// Bodies of the supersonic benchmarks (docs/method.md sec. 4.1, 4.2) for the wall tests.

#include <cmath>
#include <numbers>

#include <shockbench/solver/boundaries/body.hpp>

namespace shockbench::solver::test {

// The Mach 3 wind-tunnel floor with its step (0.2 high, face at x = 0.6), body below.
inline Body step_floor(double x_face = 0.6, double top = 0.2, double floor = 0.0) {
  return Body{"step",
              {Vec<2>(3.5, top), Vec<2>(x_face, top), Vec<2>(x_face, floor), Vec<2>(-0.5, floor)},
              false};
}

// Floor with a ramp of theta degrees starting at x_start, body below.
inline Body wedge_floor(double theta_deg, double x_start = 0.2, double floor = 0.0) {
  const double t = std::tan(theta_deg * std::numbers::pi / 180.0);
  const double x_end = x_start + 2.3;
  return Body{
      "wedge",
      {Vec<2>(x_end, floor + (x_end - x_start) * t), Vec<2>(x_start, floor), Vec<2>(-0.5, floor)},
      false};
}

// A square standing on a corner (walls at 45 deg), counter-clockwise.
inline Body diamond(const Vec<2>& centre, double half_diagonal) {
  const double r = half_diagonal;
  return Body{"diamond",
              {centre + Vec<2>(r, 0), centre + Vec<2>(0, r), centre + Vec<2>(-r, 0),
               centre + Vec<2>(0, -r)},
              true};
}

}  // namespace shockbench::solver::test
