#pragma once
// A kernel profile of one dimension as plain data: what the curvilinear tables are built from
// (curvilinear_table.hpp), so that their quadrature is compiled once instead of once per kernel.

#include <vector>

namespace shockbench::solver {

struct RadialProfile {
  double support = 0.0;             // in units of h
  std::vector<double> breakpoints;  // ends of the polynomial pieces in units of h, last = support
  double (*f)(double) = nullptr;    // profile f(q), zero for q >= support
  double (*df)(double) = nullptr;   // df/dq
};

// The profile of K = Kernel<Def, Dim> (kernel.hpp).
template <typename K>
RadialProfile radial_profile() {
  const auto& b = K::Definition::breakpoints;
  return {K::support, std::vector<double>(b.begin(), b.end()), &K::f, &K::df};
}

}  // namespace shockbench::solver
