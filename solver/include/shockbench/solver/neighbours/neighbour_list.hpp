#pragma once
// Neighbour lists in compressed-row form: the neighbours of particle i are
// index[offset[i] .. offset[i+1]). Produced by the cell list (production) and the brute-force
// search (test oracle); consumed by the density and force loops.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace shockbench::solver {

struct NeighbourList {
  std::vector<std::size_t> offset;  // size n + 1
  std::vector<std::uint32_t> index;

  std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index.data() + offset[i], offset[i + 1] - offset[i]};
  }
  std::size_t pairs() const { return index.size(); }
};

}  // namespace shockbench::solver
