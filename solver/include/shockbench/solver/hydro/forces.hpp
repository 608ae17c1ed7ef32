#pragma once
// The force pass: dv/dt, du/dt and the per-particle signal speed for active particles
// i < n_active, by a gather loop (each i sums the pair terms over its neighbours j; OpenMP over
// i, no atomics) or, at one thread, by a symmetric sweep (each pair once, both sides: see
// PairSweep). Ghosts (i >= n_active) take part as neighbours only.
//
// Reads, for every particle (active and ghosts): x, v, m, rho, h, omega, p, cs, u, and alpha
// (time-dependent switches) or div_v, curl_v (Balsara). Writes a[i], dudt[i] for i < n_active
// and work.v_sig[i] = max(c_i, max_j signal_speed_ij), the input of time_step().
// The list must contain every pair with |x_ij| < support max(h_i, h_j) at the current h; pairs
// beyond that are skipped (so a list with a skin is fine).
//
// The loops themselves and their pair buffers are private to the solver (force_loops.hpp in its
// sources); compute_forces is the entry point.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/core/vector.hpp>
#include <shockbench/solver/hydro/hydro_pair.hpp>
#include <shockbench/solver/hydro/pair_kicks.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

// How the force pass visits the pairs. gather: every active particle sums over its own list
// (OpenMP over particles, no write to another particle: the result does not depend on the
// thread count). symmetric: one thread visits each pair once, from its lower index, and adds to
// both sides: half the neighbour loads and pair evaluations (0.7x the pass's time on the 3D
// Sedov lattice, 0.8x on the 2D one: bench_loops ForcePass). automatic: symmetric at one
// thread, else gather. The two agree to round-off (conservation_test).
enum class PairSweep { automatic, gather, symmetric };

template <int Dim>
struct PairBuffers;  // one pair buffer per thread (force_loops.hpp)

// Scratch of the force pass, reused between calls.
template <int Dim>
struct ForceWorkspace {
  std::vector<ForceSource<Dim>> source;     // every particle, rebuilt each call
  std::vector<double> v_sig;                // per active particle (time_step input)
  std::unique_ptr<PairBuffers<Dim>> pairs;  // made by the first pass
  PairSweep sweep = PairSweep::automatic;
  // Individual time steps (pair_kicks.hpp): set before a pass, every particle's clock (reals,
  // then ghosts, whose clock is far_clock) and the reals not evaluated now that have an
  // evaluated neighbour. With pair_kicks, the pass also writes the closing kicks close_v,
  // close_u and the opening ones open_v, open_u: for an evaluated real, the sum over its pairs
  // of the rates times (pair weight - its own weight); for a listed real not evaluated, the sum
  // over its evaluated neighbours of the rates times the pair weight.
  std::vector<PairClock> clocks;
  // 0 or 1 per particle: a row not marked takes only its marked partners (the evaluated ones in
  // a pass, the revised ones in a revision), which are all that kick it.
  std::vector<std::uint8_t> marked;
  bool pair_kicks = false;  // the pass kicks pairs (false: every clock alike, own steps do)
  bool revising = false;    // revise_pair_kicks under way
  std::vector<std::uint32_t> passive;
  std::vector<Vec<Dim>> close_v, open_v;
  std::vector<double> close_u, open_u;
  // For an evaluated real, its rates over the pairs whose next kick ends its next step: the
  // others are kicked on their partners' steps, so they do not predict its state in mid-step.
  std::vector<Vec<Dim>> own_step_a;
  std::vector<double> own_step_dudt;

  ForceWorkspace();
  ForceWorkspace(const ForceWorkspace& other);
  ForceWorkspace(ForceWorkspace&& other) noexcept;
  ForceWorkspace& operator=(const ForceWorkspace& other);
  ForceWorkspace& operator=(ForceWorkspace&& other) noexcept;
  ~ForceWorkspace();
};

// Run-time kernel dispatch of the force loops (instantiated for Dim = 1, 2, 3 in the library).
// `only`: the rates of those particles alone (individual time steps), by the gather loop; the
// others' a, dudt and v_sig are left as they were. Empty: every i < n_active. With work.clocks,
// the gather loop over `only` (or every i < n_active) and over work.passive, with the kicks.
template <int Dim>
void compute_forces(ParticleSet<Dim>& particles, std::size_t n_active, const NeighbourList& list,
                    const Box<Dim>& box, const Scheme& scheme, ForceWorkspace<Dim>& work,
                    std::span<const std::uint32_t> only = {});

// Individual time steps: after the last compute_forces, with the same sources and lists, the
// revision kicks (pair_revision_weight) of the pairs of the rows `rows` into work.open_v and
// work.open_u (close_v, close_u zero); nothing else is written. work.marked: the reals whose
// next interval changed.
template <int Dim>
void revise_pair_kicks(ParticleSet<Dim>& particles, std::size_t n_active, const NeighbourList& list,
                       const Box<Dim>& box, const Scheme& scheme, ForceWorkspace<Dim>& work,
                       std::span<const std::uint32_t> rows);

}  // namespace shockbench::solver
