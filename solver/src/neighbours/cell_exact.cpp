// No fused multiply-add here: -march=native lets GCC contract a*b + c into one rounding, which
// would make the cell list disagree with the brute-force oracle (compiled for plain x86-64) on
// pairs at exactly the interaction radius, such as lattice neighbours. The pragma comes before
// the includes so that the inlined Box and Eigen code is compiled under it too.
#pragma GCC optimize("fp-contract=off")

#include "neighbours/cell_exact.hpp"

#include <algorithm>

namespace shockbench::solver::detail {

template <int Dim>
bool oracle_pair(const Box<Dim>& box, const Vec<Dim>& xi, const Vec<Dim>& xj, double hi, double hj,
                 double support) {
  const double reach = support * std::max(hi, hj);
  return box.separation(xi, xj).squaredNorm() < reach * reach;
}

template bool oracle_pair<1>(const Box<1>&, const Vec<1>&, const Vec<1>&, double, double, double);
template bool oracle_pair<2>(const Box<2>&, const Vec<2>&, const Vec<2>&, double, double, double);
template bool oracle_pair<3>(const Box<3>&, const Vec<3>&, const Vec<3>&, double, double, double);

}  // namespace shockbench::solver::detail
