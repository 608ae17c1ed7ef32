#pragma once
// The Regularization section of a case or variant (Regularized SPH, docs/method.md secs. 2-3): when
// `enabled: true`, a run regularizes onto the level lattices (solver/regularization_driver.hpp).
// Keys (defaults in brackets):
//   enabled [false]             the switch; without it the section is ignored (a case file may
//                               hold regions for the variants that use them)
//   interval [5]                N_reg: every N_reg steps (0: never by count)
//   max_displacement [0]        delta: also when max |x - x_lattice| / Delta > delta (0: off)
//   max_unity_error [0]         also when max |sum V W - 1| exceeds it (0: off)
//   transfer [scatter]          scatter | gather
//   transfer_kernel [particle]  particle | mean_h | kernel_average | m4prime (TransferSmoothing)
//   gather_correction [linear]  none | shepard | linear
//   alpha_rule [interpolate]    interpolate | reset (alpha of the new particles)
//   levels [0]                  K: levels 0 ... K, h_k = h_0 2^-k
//   coarse_spacing [1]          Delta_0 in units of 1 / resolution (h_0 = eta Delta_0, eta the
//                               scheme's): with K levels the finest spacing is
//                               coarse_spacing 2^-K / resolution
//   regions []                  static boxes, flat: level, lo_1..lo_d, hi_1..hi_d, level, ...
//   refine [false]              dynamic refinement by h |grad f| / f (refinement.hpp)
//   refine_field [both]         density | pressure | both (the larger of the two indicators)
//   r_up [0.1], r_down [0.02]   refine above, coarsen below (dimensionless)
//   buffer [2]                  buffer half-width in coarse smoothing lengths (>= 2)
//   start [nearest]             the initial state onto the lattice: nearest (nearest-particle
//                               sampling, keeps jumps sharp), transfer (the transfer above),
//                               none

#include <optional>

#include <shockbench/solver/regularization/regularization_driver.hpp>
#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

// The plan, or nullopt when the section does not enable regularization. kernel, eta: the
// scheme's; resolution: the run's (particles per unit length). Throws ParameterError naming the
// key for a bad value.
template <int Dim>
std::optional<solver::RegularizationPlan<Dim>> read_regularization(ParameterSet& p,
                                                                   solver::KernelType kernel,
                                                                   double eta, double resolution);

}  // namespace shockbench::verification
