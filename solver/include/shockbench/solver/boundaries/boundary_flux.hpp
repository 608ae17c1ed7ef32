#pragma once
// What crossed an open boundary in one call: the particle count and their mass, momentum and
// energies, so conservation diagnostics over the real particles can add the inflow and subtract
// the outflow (M(t) - M0 = inflow - outflow, likewise for momentum and energy).

#include <cstddef>

#include <shockbench/solver/core/diagnostics.hpp>

namespace shockbench::solver {

template <int Dim>
struct BoundaryFlux {
  std::size_t particles = 0;    // how many joined (inflow) or left (outflow) the real particles
  ConservedTotals<Dim> totals;  // sum m, sum m v, sum m |v|^2 / 2, sum m u over them

  void add(double m, const Vec<Dim>& v, double u) {
    ++particles;
    totals.mass += m;
    totals.momentum += m * v;
    totals.kinetic += 0.5 * m * v.squaredNorm();
    totals.thermal += m * u;
  }
};

}  // namespace shockbench::solver
