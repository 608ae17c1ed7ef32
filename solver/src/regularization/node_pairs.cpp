#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/enum_names.hpp"

#include <shockbench/solver/boundaries/wall_reflection.hpp>
#include <shockbench/solver/regularization/node_pairs.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<NodeSearch, 2> search_names{{
    {NodeSearch::binned, "binned"},
    {NodeSearch::brute_force, "brute_force"},
}};
}  // namespace

NodeSearch parse_node_search(std::string_view name) {
  return parse_enum("node search", name, search_names);
}

std::string_view to_string(NodeSearch search) {
  return enum_name(search, search_names);
}

namespace {

// A uniform grid of the nodes over the box (counting sort by bin).
template <int Dim>
class NodeBins {
 public:
  NodeBins(std::span<const Vec<Dim>> nodes, const Box<Dim>& box, double min_reach) : box_(box) {
    double bin = min_reach;
    // Cap the bin count near the node count: fine reaches in a coarse region would otherwise
    // make mostly empty bins.
    const double cap = 4.0 * static_cast<double>(nodes.size()) + 64.0;
    for (;;) {
      double total = 1.0;
      for (int a = 0; a < Dim; ++a) {
        n_[a] =
            std::max<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>((box.hi[a] - box.lo[a]) / bin));
        total *= static_cast<double>(n_[a]);
      }
      if (total <= cap) break;
      bin *= std::pow(total / cap, 1.0 / Dim) * 1.01;
    }
    std::size_t total = 1;
    for (int a = 0; a < Dim; ++a) {
      size_[a] = (box.hi[a] - box.lo[a]) / static_cast<double>(n_[a]);
      total *= static_cast<std::size_t>(n_[a]);
    }
    start_.assign(total + 1, 0);
    std::vector<std::size_t> bin_of(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      std::size_t b = 0;
      for (int a = Dim - 1; a >= 0; --a) {
        const auto c = std::clamp<std::ptrdiff_t>(
            static_cast<std::ptrdiff_t>(std::floor((nodes[k][a] - box.lo[a]) / size_[a])), 0,
            n_[a] - 1);
        b = b * static_cast<std::size_t>(n_[a]) + static_cast<std::size_t>(c);
      }
      bin_of[k] = b;
      ++start_[b + 1];
    }
    for (std::size_t b = 0; b < total; ++b) start_[b + 1] += start_[b];
    members_.resize(nodes.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      members_[fill[bin_of[k]]++] = static_cast<std::uint32_t>(k);
    }
  }

  // Calls f(k) for every node in the bins that can hold a node within r of p.
  template <typename F>
  void for_each_candidate(const Vec<Dim>& p, double r, F&& f) const {
    std::array<std::ptrdiff_t, Dim> first{};
    std::array<std::ptrdiff_t, Dim> count{};
    for (int a = 0; a < Dim; ++a) {
      const auto c = static_cast<std::ptrdiff_t>(std::floor((p[a] - box_.lo[a]) / size_[a]));
      const auto m = static_cast<std::ptrdiff_t>(std::ceil(r / size_[a]));
      if (box_.periodic[a]) {
        if (2 * m + 1 >= n_[a]) {
          first[a] = 0;
          count[a] = n_[a];
        } else {
          first[a] = c - m;
          count[a] = 2 * m + 1;
        }
      } else {
        first[a] = std::max<std::ptrdiff_t>(0, c - m);
        count[a] = std::min<std::ptrdiff_t>(n_[a] - 1, c + m) - first[a] + 1;
        if (count[a] <= 0) return;
      }
    }
    std::array<std::ptrdiff_t, Dim> t{};
    for (;;) {
      std::size_t b = 0;
      for (int a = Dim - 1; a >= 0; --a) {
        const std::ptrdiff_t i = ((first[a] + t[a]) % n_[a] + n_[a]) % n_[a];
        b = b * static_cast<std::size_t>(n_[a]) + static_cast<std::size_t>(i);
      }
      for (std::size_t s = start_[b]; s < start_[b + 1]; ++s) f(members_[s]);
      int a = 0;
      while (a < Dim && ++t[a] == count[a]) t[a++] = 0;
      if (a == Dim) return;
    }
  }

 private:
  Box<Dim> box_;
  std::array<std::ptrdiff_t, Dim> n_{};
  Vec<Dim> size_ = Vec<Dim>::Zero();
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> members_;
};

// The reflection patterns of x within reach r of wall faces, 0 (direct) first.
template <int Dim>
std::size_t wall_patterns(const Vec<Dim>& x, double r, const BoxFaces<Dim>& domain,
                          bool mirror_walls, std::array<ReflectionPattern, 27>& out) {
  std::array<std::array<ReflectionPattern, 3>, Dim> options{};
  std::array<std::size_t, Dim> n_options{};
  std::size_t combinations = 1;
  for (int a = 0; a < Dim; ++a) {
    options[a][0] = 0;
    n_options[a] = 1;
    if (mirror_walls) {
      if (domain.is_wall(a, 0) && x[a] - domain.box.lo[a] < r) {
        options[a][n_options[a]++] = reflect_bit(a, 0);
      }
      if (domain.is_wall(a, 1) && domain.box.hi[a] - x[a] < r) {
        options[a][n_options[a]++] = reflect_bit(a, 1);
      }
    }
    combinations *= n_options[a];
  }
  for (std::size_t c = 0; c < combinations; ++c) {
    std::size_t rest = c;
    ReflectionPattern pattern = 0;
    for (int a = 0; a < Dim; ++a) {
      pattern |= options[a][rest % n_options[a]];
      rest /= n_options[a];
    }
    out[c] = pattern;
  }
  return combinations;
}

}  // namespace

template <int Dim>
NodePairs find_node_pairs(std::span<const Vec<Dim>> x, std::span<const double> reach,
                          std::span<const Vec<Dim>> nodes, std::span<const double> node_reach,
                          const BoxFaces<Dim>& domain, bool mirror_walls, NodeSearch search) {
  domain.validate();
  if (x.size() != reach.size()) {
    throw std::invalid_argument("find_node_pairs: x and reach must have the same length");
  }
  if (!node_reach.empty() && node_reach.size() != nodes.size()) {
    throw std::invalid_argument("find_node_pairs: node_reach must be empty or one per node");
  }
  double max_node_reach = 0.0;
  for (const double q : node_reach) {
    if (!(q >= 0.0) || !std::isfinite(q)) {
      throw std::invalid_argument("find_node_pairs: node reach must be finite and >= 0");
    }
    max_node_reach = std::max(max_node_reach, q);
  }
  if (nodes.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("find_node_pairs: at most 2^32 - 1 nodes");
  }
  double min_reach = std::numeric_limits<double>::infinity();
  double max_reach = 0.0;
  for (std::size_t j = 0; j < reach.size(); ++j) {
    if (!(reach[j] > 0.0) || !std::isfinite(reach[j])) {
      throw std::invalid_argument("find_node_pairs: reach of old particle " + std::to_string(j)
                                  + " must be finite and > 0 (got " + std::to_string(reach[j])
                                  + ")");
    }
    min_reach = std::min(min_reach, reach[j]);
    max_reach = std::max(max_reach, reach[j]);
  }
  max_reach = std::max(max_reach, max_node_reach);
  const Box<Dim>& box = domain.box;
  for (int a = 0; a < Dim; ++a) {
    if (box.periodic[a] && box.hi[a] - box.lo[a] < 2.0 * max_reach) {
      throw std::invalid_argument("find_node_pairs: periodic axis " + std::to_string(a)
                                  + " is shorter than twice the largest reach "
                                  + std::to_string(max_reach));
    }
  }

  NodePairs pairs;
  pairs.offset.assign(x.size() + 1, 0);
  if (x.empty()) return pairs;
  std::optional<NodeBins<Dim>> bins;
  if (search == NodeSearch::binned) bins.emplace(nodes, box, min_reach);
  std::vector<std::pair<std::uint32_t, ReflectionPattern>> row;
  std::array<ReflectionPattern, 27> patterns{};
  for (std::size_t j = 0; j < x.size(); ++j) {
    row.clear();
    const double r = reach[j];
    const double search_radius = std::max(r, max_node_reach);
    const std::size_t n_patterns =
        wall_patterns(x[j], search_radius, domain, mirror_walls, patterns);
    for (std::size_t q = 0; q < n_patterns; ++q) {
      const Vec<Dim> image = reflect_point(x[j], patterns[q], box);
      const auto test = [&](std::uint32_t k) {
        const double r_jk = node_reach.empty() ? r : std::max(r, node_reach[k]);
        if (box.separation(nodes[k], image).squaredNorm() < r_jk * r_jk) {
          row.emplace_back(k, patterns[q]);
        }
      };
      if (search == NodeSearch::binned) {
        bins->for_each_candidate(image, search_radius, test);
      } else {
        for (std::size_t k = 0; k < nodes.size(); ++k) test(static_cast<std::uint32_t>(k));
      }
    }
    std::sort(row.begin(), row.end());
    for (const auto& [k, pattern] : row) {
      pairs.index.push_back(k);
      pairs.pattern.push_back(pattern);
    }
    pairs.offset[j + 1] = pairs.index.size();
  }
  return pairs;
}

NodePairs transpose_node_pairs(const NodePairs& pairs, std::size_t n_columns) {
  NodePairs t;
  t.offset.assign(n_columns + 1, 0);
  for (const std::uint32_t k : pairs.index) {
    if (k >= n_columns) {
      throw std::invalid_argument("transpose_node_pairs: index " + std::to_string(k)
                                  + " is not below the column count " + std::to_string(n_columns));
    }
    ++t.offset[k + 1];
  }
  for (std::size_t k = 0; k < n_columns; ++k) t.offset[k + 1] += t.offset[k];
  t.index.resize(pairs.pairs());
  t.pattern.resize(pairs.pairs());
  std::vector<std::size_t> fill(t.offset.begin(), t.offset.end() - 1);
  // Rows in increasing order, each sorted by (index, pattern): every output row comes out sorted.
  for (std::size_t j = 0; j < pairs.rows(); ++j) {
    for (std::size_t s = pairs.offset[j]; s < pairs.offset[j + 1]; ++s) {
      const std::size_t slot = fill[pairs.index[s]]++;
      t.index[slot] = static_cast<std::uint32_t>(j);
      t.pattern[slot] = pairs.pattern[s];
    }
  }
  return t;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                         \
  template NodePairs find_node_pairs<D>(std::span<const Vec<D>>, std::span<const double>, \
                                        std::span<const Vec<D>>, std::span<const double>, \
                                        const BoxFaces<D>&, bool, NodeSearch);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
