#include "regularization/transfer.hpp"
#include <Eigen/LU>

#include <shockbench/solver/boundaries/wall_reflection.hpp>

namespace shockbench::solver::detail {

template <int Dim>
NodeFields<Dim> gather_transfer(const ParticleSet<Dim>& old, const LevelNodes<Dim>& nodes,
                                const LevelHierarchy& levels, const NodePairs& by_node,
                                const Box<Dim>& box, const RegularizationOptions& options) {
  using Moment = Eigen::Matrix<double, Dim + 1, Dim + 1>;
  using Basis = Eigen::Matrix<double, Dim + 1, 1>;
  NodeFields<Dim> out;
  out.resize(nodes.size());
  const bool conservative = options.gather_variables == GatherVariables::conservative;

  with_kernel<Dim>(options.kernel, [&]<typename K>() {
    std::vector<double> w;         // W~_kj of the pairs of one node
    std::vector<Vec<Dim>> offset;  // x_j (image) - y_k, in units of h_k
    std::vector<double> plain;     // uncorrected W_kj
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const std::size_t begin = by_node.offset[k];
      const std::size_t end = by_node.offset[k + 1];
      if (begin == end) continue;  // nothing within reach: m_k = 0, dropped
      const double h_node = levels.h(nodes.level[k]);
      w.resize(end - begin);
      offset.resize(end - begin);
      double shepard = 0.0;
      Moment moment = Moment::Zero();
      for (std::size_t s = begin; s < end; ++s) {
        const std::uint32_t j = by_node.index[s];
        const Vec<Dim> image = reflect_point(old.x[j], by_node.pattern[s], box);
        const Vec<Dim> d = box.separation(image, nodes.x[k]);
        const double wkj = transfer_kernel<K>(options.smoothing, d.norm(), old.h[j], h_node);
        const double volume = old.m[j] / old.rho[j];
        w[s - begin] = wkj;
        offset[s - begin] = d / h_node;
        shepard += volume * wkj;
        if (options.gather_correction == GatherCorrection::linear) {
          Basis p;
          p << 1.0, offset[s - begin];
          moment += volume * wkj * p * p.transpose();
        }
      }
      if (!(shepard > 0.0)) continue;

      // The corrected weights, and the density they give.
      const auto density = [&]() {
        double rho = 0.0;
        for (std::size_t s = begin; s < end; ++s) rho += old.m[by_node.index[s]] * w[s - begin];
        return rho;
      };
      double rho = 0.0;
      if (options.gather_correction == GatherCorrection::none) {
        rho = density();
      } else {
        plain.assign(w.begin(), w.end());
        bool corrected = false;
        if (options.gather_correction == GatherCorrection::linear) {
          const auto lu = moment.partialPivLu();
          if (moment.allFinite() && lu.rcond() > 1e-8) {
            const Basis c = lu.solve(Basis::Unit(0));
            for (std::size_t s = 0; s < w.size(); ++s) {
              Basis p;
              p << 1.0, offset[s];
              w[s] = plain[s] * c.dot(p);
            }
            rho = density();
            corrected = rho > 0.0;
          }
          if (!corrected) ++out.shepard_fallbacks;
        }
        if (!corrected) {
          for (std::size_t s = 0; s < w.size(); ++s) w[s] = plain[s] / shepard;
          rho = density();
        }
      }
      if (!(rho > 0.0)) continue;

      // Sums over the pairs: conservative (mass-weighted) or primitive (volume-weighted).
      Vec<Dim> v = Vec<Dim>::Zero();
      double e = 0.0;
      double alpha = 0.0;
      for (std::size_t s = begin; s < end; ++s) {
        const std::uint32_t j = by_node.index[s];
        const Vec<Dim> vj = reflect_vector(old.v[j], by_node.pattern[s]);
        const double weight = w[s - begin] * (conservative ? old.m[j] : old.m[j] / old.rho[j]);
        v += weight * vj;
        e += weight * (conservative ? old.u[j] + 0.5 * vj.squaredNorm() : old.u[j]);
        alpha += old.m[j] * w[s - begin] * old.alpha[j];
      }
      if (conservative) {
        v /= rho;
        e = e / rho - 0.5 * v.squaredNorm();
      }
      if (e < 0.0) {
        e = 0.0;
        ++out.clamped_energies;
      }
      out.m[k] = rho * nodes.volume[k];
      out.v[k] = v;
      out.u[k] = e;
      out.alpha[k] = alpha / rho;
    }
  });
  return out;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                        \
  template NodeFields<D> gather_transfer<D>(const ParticleSet<D>&, const LevelNodes<D>&, \
                                            const LevelHierarchy&, const NodePairs&,     \
                                            const Box<D>&, const RegularizationOptions&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver::detail
