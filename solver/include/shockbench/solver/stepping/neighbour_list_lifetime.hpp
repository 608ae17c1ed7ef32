#pragma once
// When a Simulation's neighbour lists must be rebuilt, and the rebuild itself: the lists hold
// while criterion (*) of cell_list.hpp does (relative motion within the skin) and while no
// parent of a boundary image moved by more than the slack (see decide()); an output (a sync
// point) or a change of the particle set forces a rebuild. Owns the cell list, the lists, the
// smoothing lengths at the build and the cell-sort schedule.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

template <int Dim>
class NeighbourListLifetime {
 public:
  using Drift = typename CellList<Dim>::Drift;

  // support: the kernel support in units of h; skin: the relative Verlet skin.
  NeighbourListLifetime(double support, double skin) : cells_(support, skin), skin_(skin) {}

  // The next evaluation rebuilds; with sort, the rebuild also sorts the reals by cell.
  void force_rebuild(bool sort) {
    force_rebuild_ = true;
    if (sort) sort_due_ = true;
  }
  bool rebuild_forced() const { return force_rebuild_; }

  // The drift of the particles since the last build, the first n_anchored being the parents of
  // boundary images (CellList::drift).
  Drift drift(const ParticleSet<Dim>& particles, std::size_t n_anchored,
              const Communicator* comm = nullptr) const {
    return cells_.drift(particles, n_anchored, comm);
  }
  // Whether the lists must be rebuilt before an evaluation. The boundary images are complete
  // while every parent moved by no more than the slack (see simulation.cpp).
  static bool must_rebuild(const Drift& drift, bool images) {
    return !drift.lists_hold() || (images && !(drift.anchored <= drift.slack));
  }
  // Records the drift of an evaluation that kept the lists, for rebuild_expected().
  void keep(const Drift& drift, bool images);
  // Predicts from the drift of the last two evaluations whether the next one rebuilds (always
  // true while a rebuild is forced); reads only what the evaluations since the last rebuild
  // measured, so a restart repeats it.
  bool rebuild_expected() const {
    return force_rebuild_ || 2.0 * (drift_spread_ + drift_growth_) > drift_slack_
           || drift_anchored_ + drift_anchored_growth_ > drift_slack_;
  }

  // True if a rebuild at `step` sorts the reals by cell (every kSortInterval steps, and after a
  // start, a sync point or a change of the set).
  bool sort_due(std::int64_t step) const {
    return sort_due_ || step - last_sort_step_ >= kSortInterval;
  }
  // Sorts particles [0, size) (the reals only) by cell at `step`; follow(order) is called with
  // the permutation before the particles are permuted, for anything that must follow the sort.
  template <typename Follow>
  void sort_by_cell(ParticleSet<Dim>& particles, const Box<Dim>& box, std::int64_t step,
                    Follow&& follow) {
    cells_.build(particles, box);
    follow(cells_.sort_order());
    cells_.sort_by_cell(particles);
    sort_due_ = false;
    last_sort_step_ = step;
  }
  // Builds the lists over every particle (reals and boundary images).
  void build(const ParticleSet<Dim>& particles, const Box<Dim>& box);
  // Forgets the drift of the evaluations before a rebuild (the predictions start again).
  void forget_drift();

  // The radius within which the lists are complete for each of the first n particles:
  // support (1 + skin) h0_i - 2 spread (the proof of (*)).
  std::span<const double> reach(std::size_t n, double support, double spread);

  const NeighbourList& list() const { return list_; }
  std::size_t rebuilds() const { return rebuilds_; }
  void restore_rebuilds(std::size_t rebuilds) { rebuilds_ = rebuilds; }  // a restart's count

 private:
  // Sorting by cell keeps the loops' memory access local; particles move a fraction of h per
  // step, so a sort every kSortInterval steps keeps nearly all of that. The schedule depends
  // only on steps since a start or a sync point, both of which sort: restarts stay bit for bit.
  static constexpr std::int64_t kSortInterval = 8;

  CellList<Dim> cells_;
  double skin_ = 0.0;
  NeighbourList list_;
  std::vector<double> h_at_build_, reach_;
  bool force_rebuild_ = true;
  bool sort_due_ = true;
  std::int64_t last_sort_step_ = 0;
  std::size_t rebuilds_ = 0;
  // The lists' drift at the last evaluation (0 and infinity right after a rebuild) and its
  // growth since the one before.
  double drift_spread_ = 0.0, drift_growth_ = 0.0;
  double drift_anchored_ = 0.0, drift_anchored_growth_ = 0.0;
  double drift_slack_ = std::numeric_limits<double>::infinity();
};

}  // namespace shockbench::solver
