// The node pair search of a regularization: the binned search against the brute-force oracle,
// and a hand-counted 1D case with a wall image.

#include <algorithm>
#include <string>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/regularization/node_pairs.hpp>

namespace shockbench::solver {
namespace {

// 1D, wall at x = 0, nodes at 0.5, 1.5, 2.5 (spacing 1), one particle at 0.2 with reach 1:
// direct pair with node 0 (distance 0.3); its image at -0.2 is 0.7 from node 0 (a mirror pair);
// node 1 is 1.3 away (no pair).
TEST(NodePairs, HandCountedWallImage) {
  const auto domain = BoxFaces<1>::with_axes(Vec<1>(0.0), Vec<1>(3.0), {FaceKind::wall});
  const std::vector<Vec<1>> x{Vec<1>(0.2)};
  const std::vector<double> reach{1.0};
  const std::vector<Vec<1>> nodes{Vec<1>(0.5), Vec<1>(1.5), Vec<1>(2.5)};
  for (const auto search : {NodeSearch::binned, NodeSearch::brute_force}) {
    const auto pairs = find_node_pairs<1>(x, reach, nodes, {}, domain, true, search);
    ASSERT_EQ(pairs.pairs(), 2u);
    EXPECT_EQ(pairs.index[0], 0u);
    EXPECT_EQ(pairs.pattern[0], 0);
    EXPECT_EQ(pairs.index[1], 0u);
    EXPECT_EQ(pairs.pattern[1], reflect_bit(0, 0));
    // Without mirror images only the direct pair.
    EXPECT_EQ(find_node_pairs<1>(x, reach, nodes, {}, domain, false, search).pairs(), 1u);
    // A node reach of 1.5 for node 1 adds the pair (distance 1.3 < max(1, 1.5)).
    const std::vector<double> node_reach{0.0, 1.5, 0.0};
    EXPECT_EQ(find_node_pairs<1>(x, reach, nodes, node_reach, domain, false, search).pairs(), 2u);
  }
}

template <int Dim>
void check_binned_equals_brute_force(FaceKind faces, bool with_node_reach) {
  SCOPED_TRACE(std::string(to_string(faces)) + (with_node_reach ? ", node reach" : ""));
  const LevelHierarchy levels{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 2};
  const auto domain = test::uniform_domain<Dim>(faces);
  auto grid = make_level_grid(domain.box, levels);
  LevelRegions<Dim> regions;
  regions.boxes.push_back({1, Vec<Dim>::Constant(0.25), Vec<Dim>::Constant(0.75)});
  regions.boxes.push_back({2, Vec<Dim>::Constant(0.375), Vec<Dim>::Constant(0.625)});
  apply_level_regions(grid, regions, levels);
  const auto nodes = make_level_nodes<Dim>(grid, {});
  // Old particles: the coarse lattice perturbed, plus a few from the fine levels.
  auto old = test::particles_on_nodes(
      make_level_nodes<Dim>(make_level_grid(domain.box, levels), {}), levels, 1.0);
  for (std::size_t i = 0; i < nodes.size(); i += 7) {
    old.resize(old.size() + 1);
    old.x.back() = nodes.x[i];
    old.h.back() = levels.h(nodes.level[i]);
  }
  test::perturb(old, domain, levels.eta, 0.5, 3);
  std::vector<double> reach(old.size());
  for (std::size_t j = 0; j < old.size(); ++j) reach[j] = 2.0 * old.h[j];
  std::vector<double> node_reach;
  if (with_node_reach) {
    for (std::size_t k = 0; k < nodes.size(); ++k)
      node_reach.push_back(2.0 * levels.h(nodes.level[k]));
  }
  const auto binned =
      find_node_pairs<Dim>(old.x, reach, nodes.x, node_reach, domain, true, NodeSearch::binned);
  const auto brute = find_node_pairs<Dim>(old.x, reach, nodes.x, node_reach, domain, true,
                                          NodeSearch::brute_force);
  EXPECT_GT(brute.pairs(), old.size());
  EXPECT_EQ(binned.offset, brute.offset);
  EXPECT_EQ(binned.index, brute.index);
  EXPECT_EQ(binned.pattern, brute.pattern);
  if (faces == FaceKind::wall) {
    EXPECT_TRUE(std::any_of(brute.pattern.begin(), brute.pattern.end(),
                            [](ReflectionPattern p) { return p != 0; }));
  }

  // Transposing twice gives the list back; every node row is sorted by old index.
  const auto by_node = transpose_node_pairs(brute, nodes.size());
  EXPECT_EQ(by_node.pairs(), brute.pairs());
  const auto back = transpose_node_pairs(by_node, old.size());
  EXPECT_EQ(back.offset, brute.offset);
  EXPECT_EQ(back.index, brute.index);
  EXPECT_EQ(back.pattern, brute.pattern);
}

TEST(NodePairs, BinnedEqualsBruteForce) {
  for (const FaceKind faces : {FaceKind::periodic, FaceKind::wall, FaceKind::open}) {
    for (const bool node_reach : {false, true}) {
      check_binned_equals_brute_force<1>(faces, node_reach);
      check_binned_equals_brute_force<2>(faces, node_reach);
      check_binned_equals_brute_force<3>(faces, node_reach);
    }
  }
}

TEST(NodePairs, RejectsBadInput) {
  const auto domain = test::uniform_domain<1>(FaceKind::periodic);
  const std::vector<Vec<1>> x{Vec<1>(0.5)};
  const std::vector<Vec<1>> nodes{Vec<1>(0.5)};
  const std::vector<double> zero{0.0};
  const std::vector<double> too_far{0.6};  // periodic length 1 < 2 * 0.6
  EXPECT_THROW(find_node_pairs<1>(x, zero, nodes, {}, domain, true, NodeSearch::binned),
               std::invalid_argument);
  EXPECT_THROW(find_node_pairs<1>(x, too_far, nodes, {}, domain, true, NodeSearch::binned),
               std::invalid_argument);
  EXPECT_THROW(parse_node_search("octree"), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
