#pragma once
// The two transfer rules of a regularization (regularize.hpp documents them), as used by
// regularize(): each returns the new fields at every node (m = 0 for a node that got nothing).

#include <cmath>
#include <cstddef>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/levels/level_pair.hpp>
#include <shockbench/solver/regularization/level_nodes.hpp>
#include <shockbench/solver/regularization/node_pairs.hpp>
#include <shockbench/solver/regularization/regularize.hpp>

namespace shockbench::solver::detail {

template <int Dim>
struct NodeFields {
  std::vector<double> m;
  std::vector<Vec<Dim>> v;
  std::vector<double> u;
  std::vector<double> alpha;
  std::size_t nearest_node_fallbacks = 0;
  std::size_t shepard_fallbacks = 0;
  std::size_t clamped_energies = 0;
  std::size_t positive_kernel_fallbacks = 0;

  void resize(std::size_t n) {
    m.assign(n, 0.0);
    v.assign(n, Vec<Dim>::Zero());
    u.assign(n, 0.0);
    alpha.assign(n, 0.0);
  }
};

// W_kj of the transfer at separation r, old particle h_j, node h_k.
template <typename K>
double transfer_kernel(TransferSmoothing smoothing, double r, double h_j, double h_k) {
  switch (smoothing) {
    case TransferSmoothing::particle:
      return K::W(r, h_j);
    case TransferSmoothing::mean_h:
      return pair_kernel<K>(PairSmoothing::mean_h, r, h_j, h_k).w;
    case TransferSmoothing::kernel_average:
      return pair_kernel<K>(PairSmoothing::kernel_average, r, h_j, h_k).w;
    case TransferSmoothing::m4prime:
      break;  // a tensor product of the separation's components: m4prime_weight below
  }
  return 0.0;
}

// M4'(s), s >= 0 (regularize.hpp).
inline double m4prime(double s) {
  if (s < 1.0) return 1.0 - s * s * (2.5 - 1.5 * s);
  if (s < 2.0) return 0.5 * (2.0 - s) * (2.0 - s) * (1.0 - s);
  return 0.0;
}

// prod_a M4'(|d_a| / spacing) / spacing^d.
template <int Dim>
double m4prime_weight(const Vec<Dim>& d, double spacing) {
  double w = 1.0;
  for (int a = 0; a < Dim; ++a) w *= m4prime(std::abs(d[a]) / spacing) / spacing;
  return w;
}

// by_particle: find_node_pairs rows for the old real particles [0, rows).
template <int Dim>
NodeFields<Dim> scatter_transfer(const ParticleSet<Dim>& old, const LevelNodes<Dim>& nodes,
                                 const LevelHierarchy& levels, const NodePairs& by_particle,
                                 const Box<Dim>& box, const RegularizationOptions& options);

// by_node: the same pairs transposed (rows = nodes).
template <int Dim>
NodeFields<Dim> gather_transfer(const ParticleSet<Dim>& old, const LevelNodes<Dim>& nodes,
                                const LevelHierarchy& levels, const NodePairs& by_node,
                                const Box<Dim>& box, const RegularizationOptions& options);

}  // namespace shockbench::solver::detail
