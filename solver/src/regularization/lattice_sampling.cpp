#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <shockbench/solver/regularization/lattice_sampling.hpp>

namespace shockbench::solver {

template <int Dim>
ParticleSet<Dim> sample_nearest(const ParticleSet<Dim>& old, std::size_t n_real,
                                const LevelNodes<Dim>& nodes, const LevelHierarchy& levels,
                                const Box<Dim>& box, double eta, std::int64_t first_id) {
  if (n_real == 0 || n_real > old.size()) {
    throw std::invalid_argument("sample_nearest: n_real must be in [1, old.size()]");
  }
  if (!(eta > 0.0) || !std::isfinite(eta)) {
    throw std::invalid_argument("sample_nearest: eta must be finite and > 0");
  }
  levels.validate();
  // Bins of the largest old spacing: the nearest old particle of a point inside the fluid lies
  // within about one spacing, so a search over growing shells of bins stops after one or two.
  double cell = 0.0;
  for (std::size_t j = 0; j < n_real; ++j) cell = std::max(cell, old.h[j] / eta);
  std::array<long, Dim> bins{};
  for (int a = 0; a < Dim; ++a) {
    bins[a] = std::max(1L, long((box.hi[a] - box.lo[a]) / cell));
  }
  const auto bin_of = [&](const Vec<Dim>& x, int a) {
    const double f = (x[a] - box.lo[a]) / (box.hi[a] - box.lo[a]);
    return std::clamp(long(std::floor(f * double(bins[a]))), 0L, bins[a] - 1);
  };
  std::size_t total = 1;
  for (int a = 0; a < Dim; ++a) total *= std::size_t(bins[a]);
  std::vector<std::vector<std::size_t>> members(total);
  const auto flat = [&](const std::array<long, Dim>& c) {
    std::size_t index = 0;
    for (int a = Dim - 1; a >= 0; --a) index = index * std::size_t(bins[a]) + std::size_t(c[a]);
    return index;
  };
  for (std::size_t j = 0; j < n_real; ++j) {
    std::array<long, Dim> c;
    for (int a = 0; a < Dim; ++a) c[a] = bin_of(box.wrap(old.x[j]), a);
    members[flat(c)].push_back(j);
  }
  long max_bins = 0;
  for (int a = 0; a < Dim; ++a) max_bins = std::max(max_bins, bins[a]);

  ParticleSet<Dim> p;
  p.resize(nodes.size());
  const double eta_d = std::pow(eta, Dim);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Vec<Dim>& y = nodes.x[k];
    std::array<long, Dim> centre;
    for (int a = 0; a < Dim; ++a) centre[a] = bin_of(y, a);
    double best = std::numeric_limits<double>::infinity();
    std::size_t nearest = 0;
    // Shells of half-width s bins, searched outwards, for the smallest scaled distance.
    for (long s = 0; s <= max_bins; ++s) {
      std::array<long, Dim> offset;
      offset.fill(-s);
      while (true) {
        long extent = 0;
        for (int a = 0; a < Dim; ++a) extent = std::max(extent, std::abs(offset[a]));
        if (extent == s) {  // the shell only
          std::array<long, Dim> c;
          bool inside = true;
          for (int a = 0; a < Dim; ++a) {
            long v = centre[a] + offset[a];
            if (box.periodic[a]) {
              v = ((v % bins[a]) + bins[a]) % bins[a];
            } else if (v < 0 || v >= bins[a]) {
              inside = false;
            }
            c[a] = v;
          }
          // A periodic axis shorter than the shell visits a bin twice: harmless.
          if (inside) {
            for (std::size_t j : members[flat(c)]) {
              const double spacing = old.h[j] / eta;
              const double d2 = box.separation(y, old.x[j]).squaredNorm() / (spacing * spacing);
              if (d2 < best) {
                best = d2;
                nearest = j;
              }
            }
          }
        }
        int a = 0;
        while (a < Dim && ++offset[a] > s) offset[a++] = -s;
        if (a == Dim) break;
      }
      // Old spacings are <= cell: outside the shell the scaled distance is >= s.
      if (std::isfinite(best) && std::sqrt(best) <= double(s)) break;
    }
    const std::size_t j = nearest;
    const double v_old = std::pow(old.h[j], Dim) / eta_d;
    const int level = nodes.level[k];
    p.x[k] = y;
    p.v[k] = old.v[j];
    p.u[k] = old.u[j];
    p.alpha[k] = old.alpha[j];
    p.m[k] = old.m[j] * nodes.volume[k] / v_old;
    p.rho[k] = p.m[k] / nodes.volume[k];
    p.h[k] = levels.h(level);
    p.level[k] = static_cast<std::uint8_t>(level);
    p.omega[k] = 1.0;
    p.id[k] = first_id + static_cast<std::int64_t>(k);
  }
  return p;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                        \
  template ParticleSet<D> sample_nearest<D>(const ParticleSet<D>&, std::size_t,          \
                                            const LevelNodes<D>&, const LevelHierarchy&, \
                                            const Box<D>&, double, std::int64_t);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
