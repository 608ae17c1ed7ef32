#pragma once
// Stepwise smoothing-length levels of Regularized SPH (docs/method.md sec. 2) and the block
// structure that says which level fills which part of the box.
//
// Levels: h_k = h_0 2^-k for k = 0 ... K, regularization lattice spacing Delta_k = h_k / eta.
//
// Block structure: the box is cut into the cells of the coarse (level-0) lattice, cells[a] =
// round((hi_a - lo_a) / Delta_0) per axis, so the box faces are cell faces. Each coarse cell gets
// one level k; a level-k cell is filled by its own lattice of 2^k sub-cells per axis (2^(k d) in
// all), one node at each sub-cell centre (level_nodes.hpp). Hence
//   - every box face (a wall) lies halfway between two rows of whatever level touches it;
//   - the cells of all levels nest: every coarse cell face is a face of the finer cells, and the
//     lattices of all levels are aligned (each level-k node is the centroid of the 2^d level-(k+1)
//     nodes that would fill its cell);
//   - no point of the box is filled twice: a cell holds the lattice of one level only.
// Note on a recipe of the literature ("every coarse node coincides with a fine node"): with a
// factor 2 between levels this cannot hold together with "first row Delta/2 from a wall" (sec. 3.2)
// at every level: coarse nodes sit at lo + (i + 1/2) Delta_0, fine ones at lo + (j + 1/2) Delta_0 /
// 2, never equal. The nested, cell-centred structure keeps the property that matters at a level
// jump (the interface is a cell face, each lattice stops Delta_k / 2 short of it, as at a wall) and
// the wall property on every level.
//
// Because the cell count is rounded, the actual coarse cell size per axis is (hi - lo) / cells,
// which differs from Delta_0 = h_0 / eta by at most Delta_0 / (2 L) relatively; h_k stays
// h_0 2^-k. Choose box lengths that are multiples of Delta_0 to make them agree exactly.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

// The highest level a level field can hold (levels are stored as uint8 in ParticleSet::level).
inline constexpr int max_supported_level = 10;

struct LevelHierarchy {
  double h0 = 0.0;    // smoothing length of level 0 (length)
  double eta = 1.5;   // h / Delta, the same on every level (docs/method.md sec. 2)
  int max_level = 0;  // K: levels 0 ... K

  // Throws std::invalid_argument unless h0 > 0, eta > 0 (finite) and 0 <= K <= 10.
  void validate() const;
  double h(int k) const;        // h_0 2^-k
  double spacing(int k) const;  // Delta_k = h_k / eta
};

template <int Dim>
struct LevelGrid {
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Zero();
  std::array<std::size_t, Dim> cells{};   // coarse cells per axis
  Vec<Dim> cell_size = Vec<Dim>::Zero();  // (hi - lo) / cells, per axis
  std::array<bool, Dim> periodic{};       // copied from the box (used by dilations)
  std::vector<std::uint8_t> level;        // per coarse cell, axis 0 fastest

  using Coords = std::array<std::size_t, Dim>;
  std::size_t size() const { return level.size(); }
  std::size_t index(const Coords& c) const;
  Coords coords(std::size_t index) const;
  Vec<Dim> centre(std::size_t index) const;
  double cell_volume() const { return cell_size.prod(); }
  // The cell containing x (half-open cells [lo, lo + size)), or nullopt outside [lo, hi).
  std::optional<std::size_t> cell_of(const Vec<Dim>& x) const;
  int max_level() const;  // highest level present (0 if empty)
};

// All cells at level 0. Throws std::invalid_argument for a bad hierarchy or box (hi <= lo).
template <int Dim>
LevelGrid<Dim> make_level_grid(const Box<Dim>& box, const LevelHierarchy& levels);

}  // namespace shockbench::solver
