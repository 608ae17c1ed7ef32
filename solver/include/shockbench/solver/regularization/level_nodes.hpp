#pragma once
// The new particle positions of a regularization (docs/method.md sec. 3.2): the nodes of the level
// lattices covering the fluid region, one per sub-cell of the block structure (levels.hpp).
//
// A coarse cell of level k is cut into 2^k sub-cells per axis; a node sits at each sub-cell
// centre unless that point lies inside a solid body. So each level's lattice stops half a
// spacing short of the box faces (walls) and of level interfaces, and nothing is filled twice.
// Nodes whose centres fall inside a body are simply not created; the body surface is thus
// resolved to the lattice spacing of the level that touches it.
//
// Order: coarse cells in grid order (axis 0 fastest), then sub-cells (axis 0 fastest).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <shockbench/solver/core/vector.hpp>
#include <shockbench/solver/levels/levels.hpp>

namespace shockbench::solver {

// True for a point inside a solid body (no fluid there). An empty function means no body.
template <int Dim>
using BodyPredicate = std::function<bool(const Vec<Dim>&)>;

template <int Dim>
struct LevelNodes {
  std::vector<Vec<Dim>> x;          // node positions (length)
  std::vector<std::uint8_t> level;  // level k of each node
  std::vector<double> volume;       // lattice cell volume V_k = coarse cell volume / 2^(k Dim)
  std::size_t size() const { return x.size(); }
};

template <int Dim>
LevelNodes<Dim> make_level_nodes(const LevelGrid<Dim>& grid, const BodyPredicate<Dim>& inside_body);

}  // namespace shockbench::solver
