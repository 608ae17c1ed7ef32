#pragma once
// Regularization of Regularized SPH (docs/method.md sec. 3): the old particles are replaced by new
// ones on the level lattices (level_nodes.hpp), their mass, momentum and energy transferred by one
// of two rules.
//
// scatter (docs/method.md sec. 3.3), the default: each old particle j spreads itself over the nodes
// k in its support with normalised weights
//     w_kj = V_k W(y_k - x_j, h_j) / sum_k' V_k' W(y_k' - x_j, h_j),   sum_k w_kj = 1,
//     m_k = sum_j w_kj m_j,   (m v)_k = sum_j w_kj m_j v_j,   E_k = sum_j w_kj E_j,
//     E_j = m_j (u_j + |v_j|^2 / 2),   v_k = (m v)_k / m_k,   u_k = E_k / m_k - |v_k|^2 / 2.
//   u_k is computed in the equivalent form
//     u_k = [sum_j w_kj m_j u_j + (1/2) sum_j w_kj m_j |v_j - v_k|^2] / m_k,
//   which is >= 0 by construction (no cancellation for a cold, fast gas): the kinetic energy
//   lost to the averaging reappears as heat. Mass, momentum and total energy are conserved to
//   round-off. At a wall face (mirror_walls) the node images across the wall count as nodes:
//   the share of j landing on the image of node k goes to k (unreflected, so linear momentum
//   stays exact; the remap does not exchange momentum with the wall). This makes the weights
//   symmetric on a lattice with walls, so a uniform state on the lattice is reproduced exactly
//   at walls too. An old particle with no node in its support (inside a body, beyond an open
//   face, or lost in a gap) gives everything to its nearest node (brute force over the nodes,
//   minimum image; counted in the report), so conservation still holds.
//
// gather ([S] alternative of sec. 3.3): the nodes interpolate the old fields,
//     rho_k = sum_j m_j W~_kj,   m_k = rho_k V_k,
//   conservative variables  (rho v)_k = sum_j m_j v_j W~_kj, (rho e)_k = sum_j m_j e_j W~_kj,
//                           e = u + |v|^2/2, v_k = (rho v)_k / rho_k, u_k = e_k - |v_k|^2/2;
//   or primitive variables  v_k = sum_j V_j v_j W~_kj, u_k = sum_j V_j u_j W~_kj, V_j = m_j/rho_j.
//   W~ is one of
//     none     W (the plain SPH interpolant; mass drifts by the lattice-sum error),
//     shepard  W / sum_j V_j W_kj (exact for constant fields),
//     linear   the first-order (reproducing-kernel) correction W_kj (c_k . p_kj), p = (1,
//              (x_j - y_k)/h_k), with c_k solving sum_j V_j W_kj p p^T c_k = e_1: exact for linear
//              fields on any old arrangement (falls back to shepard where the moment matrix is
//              near singular or the corrected density is not positive; counted).
//   With the conservative variables a linear v is reproduced exactly where rho is uniform; with
//   the primitive ones wherever the correction is exact. The gather conserves nothing exactly:
//   the report gives the drift. Wall faces (mirror_walls) contribute mirror images of the old
//   particles, with reflected velocities (the wall ghosts of box_walls.hpp). u_k < 0 (possible
//   with the corrected weights) is set to 0 and counted.
//
// The kernel W_kj of either rule (TransferSmoothing): the old particle's, W(y_k - x_j, h_j), as
// docs/method.md sec. 3.3 writes it (default); or a symmetric pair kernel of level_pair.hpp with
// the node's h_k, W((h_j + h_k)/2) or [W(h_j) + W(h_k)]/2, the kernels of the hydro pair loops.
// They differ only where old and new levels differ. m4prime (scatter only): the interpolating
// remeshing kernel of Monaghan 1985 / Koumoutsakos (Chaniotis, Poulikakos & Koumoutsakos 2002,
// "Remeshed SPH", docs/method.md sec. 3.3), a tensor product over the axes at the node's spacing
// Delta_k: W_kj = prod_a M4'(|y_k,a - x_j,a| / Delta_k) / Delta_k^d,
//   M4'(s) = 1 - 5/2 s^2 + 3/2 s^3 (s < 1), (2 - s)^2 (1 - s) / 2 (1 <= s < 2), 0 beyond;
// it reproduces polynomials to second degree on a lattice and is the identity for particles on
// the nodes, so a field already on the lattice is not filtered (the SPH kernels smooth it at
// every regularization); its negative lobes can undershoot at jumps: where a node would get
// m < 0 or u < 0 the old particles reaching it spread by the SPH kernel instead (counted). At a
// level jump the own-h scatter changes a uniform state on the lattice several times more than the
// pair kernels do (regularize_on_lattice_test), hence the pair kernels. The pair search reaches
// support * max(h_j, h_k).
//
// Both: x_k = y_k, level_k from the node, h_k = h_0 2^-level, Omega = 1, fresh ids
// first_id, first_id + 1, ... in node order; alpha interpolated like u (mass-weighted) or reset;
// rho = m_k / V_k or left 0 for the next density pass; a, dudt, p, cs, dalpha_dt and the velocity
// derivatives are 0 (the next density and force passes set them). Nodes that receive no mass
// (m_k = 0: nothing within reach) are dropped, so a vacuum stays empty; counted in the report.
// Only the real particles [0, n_real) of the old set are read (ghosts would double count).
//
// Cost: one binned pair search, then three passes over the pairs (scatter: weights, deposit,
// velocity spread) or one per node (gather); serial, with scratch arrays sized once per call.
//
// Call order in a driver, at a step where RegularizationTrigger::decide says so:
//   grid   = refine_levels(grid, ...)  or  make_level_grid + apply_level_regions + grade_levels
//   nodes  = make_level_nodes(grid, body)
//   result = regularize(particles, n_real, nodes, levels, domain, options, next_id)
//   particles = result.particles; next_id = result.report.next_id;
//   record = record_lattice(particles, particles.size(), levels.eta)   (displacement trigger)
//   then ghosts, the density pass and the equation of state as after any drift.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/levels/levels.hpp>
#include <shockbench/solver/regularization/level_nodes.hpp>
#include <shockbench/solver/regularization/node_pairs.hpp>

namespace shockbench::solver {

enum class TransferKind { scatter, gather };
enum class GatherCorrection { none, shepard, linear };
enum class GatherVariables { conservative, primitive };
enum class AlphaRule { interpolate, reset };
enum class DensityRule { mass_over_volume, leave_for_summation };
enum class TransferSmoothing { particle, mean_h, kernel_average, m4prime };

// Each accepts the enumerator names as written above; throws std::invalid_argument naming them.
TransferKind parse_transfer_kind(std::string_view name);
GatherCorrection parse_gather_correction(std::string_view name);
std::string_view to_string(TransferKind kind);
TransferSmoothing parse_transfer_smoothing(std::string_view name);
std::string_view to_string(GatherCorrection correction);
std::string_view to_string(TransferSmoothing smoothing);

struct RegularizationOptions {
  TransferKind transfer = TransferKind::scatter;
  KernelType kernel = KernelType::cubic;  // W of the transfer (support from support_of)
  TransferSmoothing smoothing = TransferSmoothing::particle;
  GatherCorrection gather_correction = GatherCorrection::linear;
  GatherVariables gather_variables = GatherVariables::conservative;
  AlphaRule alpha_rule = AlphaRule::interpolate;
  double alpha_reset = 0.0;  // alpha of every new particle under AlphaRule::reset (>= 0)
  DensityRule density = DensityRule::mass_over_volume;
  NodeSearch search = NodeSearch::binned;  // brute_force: the test oracle
  bool mirror_walls = true;  // wall faces of the domain take part through mirror images

  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
};

template <int Dim>
struct RegularizationReport {
  ConservedTotals<Dim> before;    // of the old real particles
  ConservedTotals<Dim> after;     // of the new particles
  ConservationErrors<Dim> drift;  // conservation_errors(before, after): relative, signed
  std::size_t old_particles = 0;
  std::size_t nodes = 0;                      // lattice nodes offered
  std::size_t new_particles = 0;              // nodes kept (nodes - empty_nodes)
  std::size_t empty_nodes = 0;                // nodes that received no mass, dropped
  std::size_t pairs = 0;                      // (old particle, node, image) pairs within reach
  std::size_t nearest_node_fallbacks = 0;     // scatter: old particles with no node in reach
  std::size_t shepard_fallbacks = 0;          // gather, linear: nodes that fell back to shepard
  std::size_t positive_kernel_fallbacks = 0;  // scatter, m4prime: old particles spread by the
                                              // SPH kernel to keep m > 0 and u >= 0
  std::size_t clamped_energies = 0;           // gather: nodes whose u < 0 was set to 0
  std::int64_t first_id = 0;                  // ids of the new particles: [first_id, next_id)
  std::int64_t next_id = 0;
};

template <int Dim>
struct Regularized {
  ParticleSet<Dim> particles;  // the new real particles (no ghosts)
  RegularizationReport<Dim> report;
};

// old: the particle set, real particles [0, n_real) (m > 0, h > 0; rho > 0 for the gather).
// nodes: the new positions (make_level_nodes), inside domain.box. levels: gives h of each level
// (node levels must not exceed levels.max_level). domain: periodic faces give minimum images,
// wall faces mirror images (if options.mirror_walls), open faces nothing. first_id: id of the
// first new particle (>= 0). Throws std::invalid_argument for bad options or inputs (naming them).
template <int Dim>
Regularized<Dim> regularize(const ParticleSet<Dim>& old, std::size_t n_real,
                            const LevelNodes<Dim>& nodes, const LevelHierarchy& levels,
                            const BoxFaces<Dim>& domain, const RegularizationOptions& options,
                            std::int64_t first_id);

}  // namespace shockbench::solver
