#pragma once
// O(N^2) neighbour search: the oracle the cell list is tested against. Pair (i, j), j != i, is a
// neighbour when |x_i - x_j| < support * max(h_i, h_j) (gather or scatter), with minimum-image
// separation in the box's periodic directions. Neighbours of each i are listed in increasing j.

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

template <int Dim>
NeighbourList brute_force_neighbours(const ParticleSet<Dim>& particles, const Box<Dim>& box,
                                     double support) {
  const std::size_t n = particles.size();
  NeighbourList list;
  list.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double reach = support * std::max(particles.h[i], particles.h[j]);
      if (box.separation(particles.x[i], particles.x[j]).squaredNorm() < reach * reach) {
        list.index.push_back(static_cast<std::uint32_t>(j));
      }
    }
    list.offset[i + 1] = list.index.size();
  }
  return list;
}

}  // namespace shockbench::solver
