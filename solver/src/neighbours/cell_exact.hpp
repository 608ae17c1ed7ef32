#pragma once
// The oracle's pair decision, for the cell list's few near-threshold candidates (private to
// solver/src). Defined in cell_exact.cpp, which is compiled without floating-point contraction
// so that it rounds exactly like brute_force_neighbours in a translation unit without FMA.

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver::detail {

// |box.separation(xi, xj)| < support * max(hi, hj), evaluated as brute_force_neighbours does.
template <int Dim>
bool oracle_pair(const Box<Dim>& box, const Vec<Dim>& xi, const Vec<Dim>& xj, double hi, double hj,
                 double support);

}  // namespace shockbench::solver::detail
