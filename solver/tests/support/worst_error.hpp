#pragma once
// Per-particle checks over many particles without one assertion each: keep the worst relative
// error (and where it was), then check that one with close_rel, which prints value, reference,
// error and tolerance.

#include <cmath>
#include <cstddef>

namespace shockbench::solver::test {

struct WorstRelativeError {
  double value = 1.0;
  double reference = 1.0;
  double error = 0.0;
  std::size_t index = 0;  // particle index of the worst case

  void add(double v, double ref, std::size_t i) {
    const double e = std::abs(v - ref) / std::abs(ref);
    if (e > error || !std::isfinite(e)) {
      value = v;
      reference = ref;
      error = std::isfinite(e) ? e : INFINITY;
      index = i;
    }
  }
};

}  // namespace shockbench::solver::test
