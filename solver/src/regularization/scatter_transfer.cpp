#include <algorithm>
#include <array>
#include <limits>

#include "regularization/transfer.hpp"

#include <shockbench/solver/boundaries/wall_reflection.hpp>

namespace shockbench::solver::detail {
namespace {

// The node nearest to x (minimum image), by brute force: only for the rare old particle that
// has no node in its support.
template <int Dim>
std::size_t nearest_node(const LevelNodes<Dim>& nodes, const Vec<Dim>& x, const Box<Dim>& box) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double d2 = box.separation(nodes.x[k], x).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  return best;
}

}  // namespace

template <int Dim>
NodeFields<Dim> scatter_transfer(const ParticleSet<Dim>& old, const LevelNodes<Dim>& nodes,
                                 const LevelHierarchy& levels, const NodePairs& by_particle,
                                 const Box<Dim>& box, const RegularizationOptions& options) {
  const std::size_t n_old = by_particle.rows();
  NodeFields<Dim> out;
  out.resize(nodes.size());
  std::vector<double> heat(nodes.size(), 0.0);  // sum_j w_kj m_j u_j
  // w_kj of every pair, then of the fallbacks (one entry per stranded particle).
  std::vector<double> weight(by_particle.pairs(), 0.0);
  std::vector<std::pair<std::size_t, std::size_t>> fallback;  // (j, nearest node)

  std::array<double, max_supported_level + 1> h_of_level{};
  for (int k = 0; k <= levels.max_level; ++k) h_of_level[k] = levels.h(k);

  const bool m4 = options.smoothing == TransferSmoothing::m4prime;
  // M4' has negative lobes: where a node would end with m <= 0 or u < 0, every old particle
  // reaching it spreads by the (positive) SPH kernel instead, and the deposit is redone; each
  // particle's weights still sum to 1, so conservation stays exact. After three rounds every
  // particle uses the SPH kernel (positive weights give m > 0 and u >= 0).
  std::vector<char> positive(n_old, m4 ? 0 : 1);
  for (int round = 0;; ++round) {
    fallback.clear();
    with_kernel<Dim>(options.kernel, [&]<typename K>() {
      for (std::size_t j = 0; j < n_old; ++j) {
        const std::size_t begin = by_particle.offset[j];
        const std::size_t end = by_particle.offset[j + 1];
        const bool use_m4 = !positive[j];
        const TransferSmoothing smoothing =
            use_m4 || !m4 ? options.smoothing : TransferSmoothing::particle;
        double total = 0.0;
        for (std::size_t s = begin; s < end; ++s) {
          const std::uint32_t k = by_particle.index[s];
          const Vec<Dim> image = reflect_point(old.x[j], by_particle.pattern[s], box);
          const Vec<Dim> d = box.separation(nodes.x[k], image);
          const double h_k = h_of_level[nodes.level[k]];
          // M4' on the coarser of the two spacings: on the node's own spacing a particle near a
          // level jump spreads its mass over the two levels' nodes with kernels of two widths,
          // which disturbs a uniform state across the jump at every regularization until the
          // refinement indicator flags it (docs/design-notes.md; regularize_on_lattice_test).
          weight[s] = nodes.volume[k]
                      * (use_m4 ? m4prime_weight<Dim>(d, std::max(h_k, old.h[j]) / levels.eta)
                                : transfer_kernel<K>(smoothing, d.norm(), old.h[j], h_k));
          total += weight[s];
        }
        if (!(total > 0.0)) {
          fallback.emplace_back(j, nearest_node(nodes, old.x[j], box));
          continue;
        }
        for (std::size_t s = begin; s < end; ++s) weight[s] /= total;
      }
    });
    out.resize(nodes.size());
    heat.assign(nodes.size(), 0.0);

    // Pass 1: mass, momentum, heat and alpha (mass-weighted).
    const auto deposit = [&](std::size_t j, std::size_t k, double w) {
      const double mw = w * old.m[j];
      out.m[k] += mw;
      out.v[k] += mw * old.v[j];
      heat[k] += mw * old.u[j];
      out.alpha[k] += mw * old.alpha[j];
    };
    for (std::size_t j = 0; j < n_old; ++j) {
      for (std::size_t s = by_particle.offset[j]; s < by_particle.offset[j + 1]; ++s) {
        deposit(j, by_particle.index[s], weight[s]);
      }
    }
    for (const auto& [j, k] : fallback) deposit(j, k, 1.0);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      if (out.m[k] > 0.0) {
        out.v[k] /= out.m[k];
        out.alpha[k] /= out.m[k];
      }
    }

    // Pass 2: the kinetic energy of the velocity spread about v_k becomes heat, so that
    // sum_k m_k (u_k + |v_k|^2/2) = sum_j E_j with u_k >= 0 (for positive weights).
    const auto spread = [&](std::size_t j, std::size_t k, double w) {
      heat[k] += 0.5 * w * old.m[j] * (old.v[j] - out.v[k]).squaredNorm();
    };
    for (std::size_t j = 0; j < n_old; ++j) {
      for (std::size_t s = by_particle.offset[j]; s < by_particle.offset[j + 1]; ++s) {
        spread(j, by_particle.index[s], weight[s]);
      }
    }
    for (const auto& [j, k] : fallback) spread(j, k, 1.0);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      if (out.m[k] > 0.0) out.u[k] = heat[k] / out.m[k];
    }
    if (!m4) break;
    // A node is bad with m < 0, or with m > 0 and u < 0 (m = 0: dropped, nothing reached it).
    std::vector<char> bad(nodes.size(), 0);
    bool any = false;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      bad[k] = out.m[k] < 0.0 || (out.m[k] > 0.0 && !(out.u[k] >= 0.0));
      any = any || bad[k];
    }
    if (!any) break;
    for (std::size_t j = 0; j < n_old; ++j) {
      if (round >= 2) positive[j] = 1;
      for (std::size_t s = by_particle.offset[j]; s < by_particle.offset[j + 1]; ++s) {
        if (bad[by_particle.index[s]]) positive[j] = 1;
      }
    }
  }
  for (std::size_t j = 0; j < n_old; ++j) {
    if (m4 && positive[j]) ++out.positive_kernel_fallbacks;
  }
  out.nearest_node_fallbacks = fallback.size();
  return out;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                         \
  template NodeFields<D> scatter_transfer<D>(const ParticleSet<D>&, const LevelNodes<D>&, \
                                             const LevelHierarchy&, const NodePairs&,     \
                                             const Box<D>&, const RegularizationOptions&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver::detail
