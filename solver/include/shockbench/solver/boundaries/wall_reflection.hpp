#pragma once
// Mirror images across the wall faces of the box, by reflection pattern (box_walls.hpp): bit 2a
// reflects across the lower face of axis a, bit 2a + 1 across the upper face.

#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/core/box.hpp>

namespace shockbench::solver {

// The image of point x: x_a -> 2 lo_a - x_a or 2 hi_a - x_a on each reflected axis.
template <int Dim>
Vec<Dim> reflect_point(Vec<Dim> x, ReflectionPattern pattern, const Box<Dim>& box) {
  for (int a = 0; a < Dim; ++a) {
    if (pattern & reflect_bit(a, 0)) x[a] = 2.0 * box.lo[a] - x[a];
    if (pattern & reflect_bit(a, 1)) x[a] = 2.0 * box.hi[a] - x[a];
  }
  return x;
}

// The image of a vector (velocity): its components normal to each reflecting face reversed.
template <int Dim>
Vec<Dim> reflect_vector(Vec<Dim> v, ReflectionPattern pattern) {
  for (int a = 0; a < Dim; ++a) {
    if (pattern & (reflect_bit(a, 0) | reflect_bit(a, 1))) v[a] = -v[a];
  }
  return v;
}

}  // namespace shockbench::solver
