#pragma once
// Small fixed-size vectors of the particle method (Eigen, no dynamic allocation).

#include <Eigen/Core>

namespace shockbench::solver {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

}  // namespace shockbench::solver
