#include <cmath>

#include <shockbench/solver/stepping/time_bins.hpp>

namespace shockbench::solver {

int bin_for(double dt, double dt_max) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !(dt_max > 0.0) || !std::isfinite(dt_max))
    throw std::invalid_argument("time bins: step " + std::to_string(dt) + " and longest step "
                                + std::to_string(dt_max) + " must be positive and finite");
  // Exact halvings of dt_max, compared in floating point: no logarithm to round the wrong way.
  int bin = 0;
  double step = dt_max;
  while (step > dt) {
    if (++bin > kMaxBin)
      throw std::invalid_argument("time bins: step " + std::to_string(dt) + " is below dt_max / 2^"
                                  + std::to_string(kMaxBin) + " (dt_max " + std::to_string(dt_max)
                                  + ")");
    step *= 0.5;
  }
  return bin;
}

}  // namespace shockbench::solver
