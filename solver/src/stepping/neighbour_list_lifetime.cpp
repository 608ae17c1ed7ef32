#include <shockbench/solver/stepping/neighbour_list_lifetime.hpp>

namespace shockbench::solver {

template <int Dim>
void NeighbourListLifetime<Dim>::keep(const Drift& drift, bool images) {
  drift_growth_ = drift.spread - drift_spread_;
  drift_spread_ = drift.spread;
  drift_anchored_growth_ = images ? drift.anchored - drift_anchored_ : 0.0;
  drift_anchored_ = images ? drift.anchored : 0.0;
  drift_slack_ = drift.slack;
}

template <int Dim>
void NeighbourListLifetime<Dim>::build(const ParticleSet<Dim>& particles, const Box<Dim>& box) {
  cells_.build(particles, box);
  cells_.neighbours(list_);
  h_at_build_.assign(particles.h.begin(), particles.h.end());
  force_rebuild_ = false;
  ++rebuilds_;
}

template <int Dim>
void NeighbourListLifetime<Dim>::forget_drift() {
  drift_spread_ = drift_growth_ = drift_anchored_ = drift_anchored_growth_ = 0.0;
  drift_slack_ = std::numeric_limits<double>::infinity();
}

template <int Dim>
std::span<const double> NeighbourListLifetime<Dim>::reach(std::size_t n, double support,
                                                          double spread) {
  reach_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    reach_[i] = support * (1.0 + skin_) * h_at_build_[i] - 2.0 * spread;
  }
  return reach_;
}

template class NeighbourListLifetime<1>;
template class NeighbourListLifetime<2>;
template class NeighbourListLifetime<3>;

}  // namespace shockbench::solver
