#pragma once
// The example's problem: Sod's shock tube (Toro 2009, test 1) at t = 0.2 on [-0.5, 0.5], as
// particles at the cell centres of a uniform row.

#include <cstddef>

#include <shockbench/reference/riemann.hpp>

namespace example {

inline constexpr double kGamma = 1.4;
inline constexpr double kTime = 0.2;
inline constexpr double kLo = -0.5, kHi = 0.5;
inline constexpr std::size_t kParticles = 400;

inline shockbench::reference::RiemannSolution sod() {
  return shockbench::reference::RiemannSolution({kGamma, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.0});
}

}  // namespace example
