#pragma once
// The comparison neighbour search: nanoflann's k-d tree (static, double coordinates) with one
// radius search per particle, the results laid out as a NeighbourList like the cell list's.
// Equal h only (one radius for every query) and open boxes only (no periodic images).

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <nanoflann.hpp>
#include <omp.h>

#include <shockbench/solver/core/vector.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::perf {

template <int Dim>
class KdTreeSearch {
 public:
  // The point-cloud adaptor nanoflann reads the positions through.
  struct Cloud {
    const std::vector<solver::Vec<Dim>>* x = nullptr;
    std::size_t kdtree_get_point_count() const { return x->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*x)[i][int(d)]; }
    template <class BBox>
    bool kdtree_get_bbox(BBox&) const {
      return false;
    }
  };
  using Metric = nanoflann::L2_Simple_Adaptor<double, Cloud, double, std::uint32_t>;
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Cloud, Dim, std::uint32_t>;

  explicit KdTreeSearch(std::size_t leaf_size = 10) : leaf_size_(leaf_size) {}

  // Builds the tree over x (which must outlive the queries).
  void build(const std::vector<solver::Vec<Dim>>& x) {
    cloud_.x = &x;
    tree_ =
        std::make_unique<Tree>(Dim, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size_));
  }

  // Every particle's neighbours j != i with |x_i - x_j| < radius, OpenMP over particles.
  void neighbours(double radius, solver::NeighbourList& out) {
    const std::size_t n = cloud_.x->size();
    const int threads = omp_get_max_threads();
    buffers_.resize(std::size_t(threads));
    count_.resize(n);
    begin_.resize(n);
    owner_.resize(n);
    const double r2 = radius * radius;  // nanoflann's L2 metric is the squared distance
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      const int nt = omp_get_num_threads();
      std::vector<std::uint32_t>& buffer = buffers_[std::size_t(t)];
      buffer.clear();
      std::vector<std::pair<std::uint32_t, double>> found;
      const nanoflann::SearchParams params(32, 0.0f, false);
      const std::size_t i0 = n * std::size_t(t) / std::size_t(nt);
      const std::size_t i1 = n * std::size_t(t + 1) / std::size_t(nt);
      for (std::size_t i = i0; i < i1; ++i) {
        tree_->radiusSearch((*cloud_.x)[i].data(), r2, found, params);
        begin_[i] = buffer.size();
        for (const auto& [j, d2] : found) {
          if (j != i) buffer.push_back(j);
        }
        count_[i] = buffer.size() - begin_[i];
        owner_[i] = std::uint16_t(t);
      }
    }
    out.offset.resize(n + 1);
    out.offset[0] = 0;
    for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] = out.offset[i] + count_[i];
    out.index.resize(out.offset[n]);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t si = 0; si < std::ptrdiff_t(n); ++si) {
      const std::size_t i = std::size_t(si);
      if (count_[i] > 0) {
        std::memcpy(out.index.data() + out.offset[i], buffers_[owner_[i]].data() + begin_[i],
                    count_[i] * sizeof(std::uint32_t));
      }
    }
  }

 private:
  std::size_t leaf_size_;
  Cloud cloud_;
  std::unique_ptr<Tree> tree_;
  std::vector<std::vector<std::uint32_t>> buffers_;
  std::vector<std::size_t> count_, begin_;
  std::vector<std::uint16_t> owner_;
};

}  // namespace shockbench::perf
