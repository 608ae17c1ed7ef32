#pragma once
// The summation density of SPH on a uniform lattice is not exactly the lattice density m/V: the
// kernel's lattice sum S = V sum_j W(|x_j|, h) differs from 1 (by 1.8e-3 for the cubic spline at
// h = 1.2 dx in 1D), a bias that does not shrink with resolution at fixed eta. Initial conditions
// that scale the particle masses by 1/S start with SPH's own density equal to the state's.

#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/core/lattice.hpp>

namespace shockbench::solver {

// S for a lattice of the given type, kernel and eta = h / (mean spacing). With `adaptive` the h
// of the grad-h solve is used: h solves h = eta (m / rho_SPH)^(1/d), i.e. h/dx = eta / S^(1/d).
template <int Dim>
double lattice_summation_factor(KernelType kernel, LatticeType lattice, double eta, bool adaptive);

}  // namespace shockbench::solver
