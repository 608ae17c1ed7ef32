#pragma once
// The axis-aligned computational box and its periodic directions.

#include <array>
#include <cmath>

#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

template <int Dim>
struct Box {
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Ones();
  std::array<bool, Dim> periodic{};  // false: open or walled in that direction

  Vec<Dim> length() const { return hi - lo; }
  // Some direction is not periodic: the box has faces that can exchange momentum.
  bool bounded() const {
    for (int k = 0; k < Dim; ++k)
      if (!periodic[k]) return true;
    return false;
  }

  // Separation a - b under the minimum-image convention in periodic directions. Valid when the
  // periodic length exceeds twice the interaction radius (checked where the box is set up).
  Vec<Dim> separation(const Vec<Dim>& a, const Vec<Dim>& b) const {
    Vec<Dim> d = a - b;
    for (int k = 0; k < Dim; ++k) {
      if (periodic[k]) {
        const double L = hi[k] - lo[k];
        d[k] -= L * std::nearbyint(d[k] / L);
      }
    }
    return d;
  }

  // Maps a position back into [lo, hi) in periodic directions.
  Vec<Dim> wrap(Vec<Dim> p) const {
    for (int k = 0; k < Dim; ++k) {
      if (periodic[k]) {
        const double L = hi[k] - lo[k];
        p[k] -= L * std::floor((p[k] - lo[k]) / L);
        if (p[k] >= hi[k]) p[k] = lo[k];  // round-off at the upper face
      }
    }
    return p;
  }
};

}  // namespace shockbench::solver
