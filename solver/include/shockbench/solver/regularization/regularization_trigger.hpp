#pragma once
// When to regularize (docs/method.md sec. 3.1): every N_reg steps, or when the particles have
// become disordered, measured by
//   displacement   max_i |x_i - x_i^lattice| / Delta_i, the largest drift from the lattice node
//                  the particle was put on at the last regularization, in units of its lattice
//                  spacing Delta_i = h_i / eta (trigger at delta ~ 0.25);
//   unity error    max_i |sum_j (m_j / rho_j) W(x_i - x_j, h_i) - 1| (self term included), the
//                  partition-of-unity error of the SPH interpolant (trigger at ~ 0.02).
//
// The lattice positions are kept by id: regularize() numbers the new particles first_id,
// first_id + 1, ... in order, so LatticeRecord::x[id - first_id] stays valid through sorting and
// removals; particles added later (inflow, ids outside the record) are not tracked.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

template <int Dim>
struct LatticeRecord {
  std::int64_t first_id = 0;
  std::vector<Vec<Dim>> x;      // lattice position of particle id first_id + n
  std::vector<double> spacing;  // its lattice spacing Delta (length)
};

// Records particles [0, n) of a freshly regularized set, whose ids must be first_id + i in
// order (as regularize() returns them); spacing = h / eta. Throws std::invalid_argument if the
// ids are not consecutive from particles.id[0] or eta is not finite and > 0.
template <int Dim>
LatticeRecord<Dim> record_lattice(const ParticleSet<Dim>& particles, std::size_t n, double eta);

struct DisorderMeasure {
  double value = 0.0;        // the largest value over the particles measured
  std::size_t index = 0;     // particle attaining it (0 if none measured)
  std::size_t measured = 0;  // particles measured
};

// max_i |x_i - x_i^lattice| / Delta_i over the real particles [0, n_real) whose id is in the
// record (minimum image in the box's periodic directions).
template <int Dim>
DisorderMeasure lattice_displacement(const ParticleSet<Dim>& particles, std::size_t n_real,
                                     const LatticeRecord<Dim>& record, const Box<Dim>& box);

// max_i |sum_j (m_j / rho_j) W(|x_i - x_j|, h_i) - 1| over the real particles [0, n_real), j
// running over i itself and its neighbour-list row (which may name ghosts). Needs rho > 0.
// Throws std::invalid_argument if the list has fewer than n_real rows.
template <int Dim>
DisorderMeasure partition_of_unity_error(const ParticleSet<Dim>& particles, std::size_t n_real,
                                         const NeighbourList& neighbours, const Box<Dim>& box,
                                         KernelType kernel);

enum class TriggerReason { none, interval, displacement, unity_error };
std::string_view to_string(TriggerReason reason);

struct RegularizationTrigger {
  int interval = 1;               // N_reg >= 0: regularize every N_reg steps; 0: never by count
  double max_displacement = 0.0;  // delta >= 0: regularize when displacement > delta; 0: off
  double max_unity_error = 0.0;   // >= 0: regularize when unity error > this; 0: off

  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
  bool uses_displacement() const { return max_displacement > 0.0; }
  bool uses_unity_error() const { return max_unity_error > 0.0; }

  // steps_since: steps taken since the last regularization (>= 1 when asked after a step).
  // displacement, unity_error: the measures above (ignored when their test is off). The first
  // reason that holds, in the order interval, displacement, unity error; none if no test holds.
  TriggerReason decide(long steps_since, double displacement, double unity_error) const;
};

}  // namespace shockbench::solver
