#pragma once
// Which new nodes each old particle reaches: the pair list that both transfers of a
// regularization read (regularize.hpp). For old particle j at x_j with reach R_j (= support h_j)
// and node k with reach Q_k (= support h_k, or none), with R_jk = max(R_j, Q_k), the pairs are
//   |y_k - x_j| < R_jk                  (minimum image on periodic axes), pattern 0, and
//   |y_k - I_P(x_j)| < R_jk             for each mirror image I_P of x_j across the wall faces
//                                       within max_k R_jk of x_j (reflection pattern P != 0, at
//                                       most one face per axis, as for wall ghosts; box_walls.hpp).
// A pair (j, k, P) reads: node k's mirror image I_P(y_k) lies in the support of j (scatter), or
// j's mirror image lies in the support of node k's position (gather); both are the same distance.
//
// Pairs of each j are sorted by (node, pattern), so the list, and everything summed over it, is
// the same whichever search produced it. Two searches:
//   binned       a uniform grid of the nodes with bins no smaller than the smallest reach;
//                each j scans the bins within its reach. O(pairs + n) for a fixed level range.
//   brute_force  every node for every j: the oracle of the binned search (tests only).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

enum class NodeSearch { binned, brute_force };

// Accepts "binned", "brute_force"; throws std::invalid_argument naming the allowed names.
NodeSearch parse_node_search(std::string_view name);
std::string_view to_string(NodeSearch search);

// Compressed rows of pairs: row r holds [offset[r], offset[r+1]). Keyed by old particle (rows
// j, index = node k) as found, or by node (rows k, index = old particle j) after transposing.
struct NodePairs {
  std::vector<std::size_t> offset;         // rows + 1 entries
  std::vector<std::uint32_t> index;        // the other member of each pair
  std::vector<ReflectionPattern> pattern;  // 0: direct; else the wall reflection of the pair

  std::size_t rows() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t pairs() const { return index.size(); }
};

// x, reach: the old particles (reach > 0, finite); nodes: the new positions (inside the box);
// node_reach: empty (pairs by the particle's reach alone) or one reach >= 0 per node (pairs by
// the larger of the two, for the symmetric transfer kernels). domain: periodic faces give
// minimum images; wall faces give mirror pairs when mirror_walls.
// Throws std::invalid_argument if the spans differ in length, a reach is not finite and > 0
// (node reach: >= 0), a periodic axis is shorter than twice the largest reach (the minimum
// image would miss pairs), or there are 2^32 nodes or more.
template <int Dim>
NodePairs find_node_pairs(std::span<const Vec<Dim>> x, std::span<const double> reach,
                          std::span<const Vec<Dim>> nodes, std::span<const double> node_reach,
                          const BoxFaces<Dim>& domain, bool mirror_walls, NodeSearch search);

// The same pairs keyed the other way round (rows = n_columns), each row sorted by (index,
// pattern). Throws std::invalid_argument if an index is >= n_columns.
NodePairs transpose_node_pairs(const NodePairs& pairs, std::size_t n_columns);

}  // namespace shockbench::solver
