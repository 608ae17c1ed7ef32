#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/boundary_crossings.hpp>

namespace shockbench::solver {

template <int Dim>
std::size_t wrap_periodic(ParticleSet<Dim>& particles, std::size_t n_real, const Box<Dim>& box) {
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n_real; ++i) {
    const Vec<Dim> wrapped = box.wrap(particles.x[i]);
    if (wrapped != particles.x[i]) {
      particles.x[i] = wrapped;
      ++moved;
    }
  }
  return moved;
}

template <int Dim>
std::size_t reflect_at_walls(ParticleSet<Dim>& particles, std::size_t n_real,
                             const BoxFaces<Dim>& spec) {
  std::size_t reflections = 0;
  for (int k = 0; k < Dim; ++k) {
    const bool lower = spec.is_wall(k, 0);
    const bool upper = spec.is_wall(k, 1);
    if (!lower && !upper) continue;
    const double lo = spec.box.lo[k];
    const double hi = spec.box.hi[k];
    for (std::size_t i = 0; i < n_real; ++i) {
      double& x = particles.x[i][k];
      if (lower && x < lo) {
        x = 2.0 * lo - x;
        particles.v[i][k] = -particles.v[i][k];
        ++reflections;
      } else if (upper && x > hi) {
        x = 2.0 * hi - x;
        particles.v[i][k] = -particles.v[i][k];
        ++reflections;
      } else {
        continue;
      }
      if ((lower && x < lo) || (upper && x > hi)) {
        throw std::runtime_error("particle id " + std::to_string(particles.id[i])
                                 + " crossed the walls of axis " + std::to_string(k)
                                 + " by more than the box length in one step (x = "
                                 + std::to_string(x) + ")");
      }
    }
  }
  return reflections;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                     \
  template std::size_t wrap_periodic<D>(ParticleSet<D>&, std::size_t, const Box<D>&); \
  template std::size_t reflect_at_walls<D>(ParticleSet<D>&, std::size_t, const BoxFaces<D>&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
