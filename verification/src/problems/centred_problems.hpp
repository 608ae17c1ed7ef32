#pragma once
// What the problems centred on the origin of a box [-half_size, half_size]^d (Sedov, Noh) share.

#include <cmath>

#include "problems/case_keys.hpp"

#include <shockbench/reference/flow_state.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::verification {

// An upper estimate of the box's particle count; `p` is a copy (Problem::particle_estimate).
inline double centred_box_estimate(ParameterSet& p, const CaseSettings& s,
                                   double default_half_size) {
  const double half = p.number(kIC, "half_size", Range{}, default_half_size);
  return std::pow(2.0 * std::abs(half) * s.resolution + 2.0, s.dim);
}

// The symmetry of the similarity solution a run in `dim` Cartesian dimensions is judged against.
inline reference::Geometry radial_geometry(int dim) {
  return dim == 1   ? reference::Geometry::planar
         : dim == 2 ? reference::Geometry::cylindrical
                    : reference::Geometry::spherical;
}

}  // namespace shockbench::verification
