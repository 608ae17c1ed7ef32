#pragma once
// Initial states onto the level lattices without smearing them: every node takes the state of
// the nearest old particle in units of that particle's spacing, |y_k - x_j| / Delta_j with
// Delta_j = h_j / eta (piecewise-constant sampling; the scaled distance puts a jump between two
// lattices of different spacing at the face of their cells, e.g. Sod's diaphragm), the start of a
// Regularized SPH run (RegularizationPlan::start = nearest). A kernel transfer (regularize.hpp)
// from the initial lattices would spread a discontinuity over the old particles' support (Sod's
// right state: 2 h of a lattice 8 times coarser); sampling keeps it sharp to one node spacing. It
// conserves nothing exactly; the report gives the change.
//
// Node k with nearest old particle j (scaled distance, minimum image in periodic directions):
//   v_k = v_j, u_k = u_j, alpha_k = alpha_j, x_k = y_k, level and h from the node,
//   m_k = m_j V_k / V_j with V_j = (h_j / eta)^d, the old particle's lattice volume
//         (initial conditions set h = eta (volume per particle)^(1/d), initial_conditions.hpp);
//         so the mass per volume, and any calibration of it, carries over;
//   rho_k = m_k / V_k (the next density pass recomputes it), ids first_id, first_id + 1, ...
// Cost: old particles binned once on a grid of the largest old spacing; each node searches the
// bins around it.

#include <cstddef>
#include <cstdint>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/levels/levels.hpp>
#include <shockbench/solver/regularization/level_nodes.hpp>

namespace shockbench::solver {

// old: real particles [0, n_real) (n_real > 0, h > 0, m > 0); eta > 0 the old particles' h over
// their spacing. Throws std::invalid_argument for bad inputs.
template <int Dim>
ParticleSet<Dim> sample_nearest(const ParticleSet<Dim>& old, std::size_t n_real,
                                const LevelNodes<Dim>& nodes, const LevelHierarchy& levels,
                                const Box<Dim>& box, double eta, std::int64_t first_id);

}  // namespace shockbench::solver
