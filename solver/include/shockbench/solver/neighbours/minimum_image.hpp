#pragma once
// Minimum-image separation for the pair loops. Same result as Box::separation, but branch-free
// and without division: non-periodic directions get period and inverse 0, so the correction
// L nearbyint(d / L) vanishes there exactly. (A per-direction branch made GCC update the vector
// through memory: a store-forwarding stall that cost 4x the whole separation.) Negating the
// input negates the output exactly (nearbyint is odd), so x_ij = -x_ji bit for bit.

#include <array>
#include <cmath>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

template <int Dim>
struct MinimumImage {
  Vec<Dim> period = Vec<Dim>::Zero();   // L in periodic directions, else 0
  Vec<Dim> inverse = Vec<Dim>::Zero();  // 1/L in periodic directions, else 0

  explicit MinimumImage(const Box<Dim>& box) {
    for (int k = 0; k < Dim; ++k) {
      if (box.periodic[k]) {
        period[k] = box.hi[k] - box.lo[k];
        inverse[k] = 1.0 / period[k];
      }
    }
  }

  // a - b, wrapped to the nearest image in periodic directions.
  Vec<Dim> operator()(const Vec<Dim>& a, const Vec<Dim>& b) const {
    Vec<Dim> d = a - b;
    for (int k = 0; k < Dim; ++k) d[k] -= period[k] * std::nearbyint(d[k] * inverse[k]);
    return d;
  }
};

// a - b: MinimumImage of a box without periodic directions, without its rounding. The pair loops
// take this for every candidate, and in the flows past bodies no direction is periodic.
template <int Dim>
struct PlainSeparation {
  Vec<Dim> operator()(const Vec<Dim>& a, const Vec<Dim>& b) const { return a - b; }
};

// Calls f(separation) with the separation the box needs: PlainSeparation if no direction is
// periodic, else MinimumImage (both give a - b bit for bit there).
template <int Dim, typename F>
decltype(auto) with_separation(const Box<Dim>& box, F&& f) {
  bool periodic = false;
  for (int k = 0; k < Dim; ++k) periodic = periodic || box.periodic[k];
  if (periodic) return f(MinimumImage<Dim>(box));
  return f(PlainSeparation<Dim>{});
}

}  // namespace shockbench::solver
