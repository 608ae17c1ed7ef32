#pragma once
// A Regularizer's state and summary as a snapshot group, so that a restart file carries what a
// restarted Regularized SPH run needs to repeat the uninterrupted one bit for bit
// (regularization_driver.hpp, header comment).
//
// Group /Regularizer: attributes StepsSince, NextId, HaveRecord, FirstId and the summary's
// counts and drifts; arrays Levels (per coarse cell), LatticePositions (Dim per particle, axis
// fastest) and LatticeSpacings.

#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/regularization/regularization_driver.hpp>

namespace shockbench::solver {

inline constexpr const char* regularizer_group_name = "Regularizer";

template <int Dim>
AttributeGroup regularizer_group(const Regularizer<Dim>& regularizer);

// Restores state and summary from the group; throws std::runtime_error naming the attribute or
// array that is missing or inconsistent (another plan, a corrupt file).
template <int Dim>
void restore_regularizer(Regularizer<Dim>& regularizer, const AttributeGroup& group);

}  // namespace shockbench::solver
