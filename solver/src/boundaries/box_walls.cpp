#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/box_walls.hpp>

namespace shockbench::solver {

template <int Dim>
std::size_t WallGhosts<Dim>::make(ParticleSet<Dim>& particles, std::size_t n_real,
                                  const BoxFaces<Dim>& spec, double reach) {
  spec.validate();
  if (!(reach > 0.0) || !std::isfinite(reach)) {
    throw std::invalid_argument("wall ghosts: reach must be finite and > 0 (got "
                                + std::to_string(reach) + ")");
  }
  if (n_real > particles.size()) {
    throw std::invalid_argument("wall ghosts: n_real exceeds the particle count");
  }
  for (int k = 0; k < Dim; ++k) {
    if (spec.is_wall(k, 0) && spec.is_wall(k, 1) && spec.box.hi[k] - spec.box.lo[k] < 2 * reach) {
      throw std::invalid_argument("wall ghosts: reach " + std::to_string(reach)
                                  + " exceeds half the box length between the walls of axis "
                                  + std::to_string(k));
    }
  }
  lo_ = spec.box.lo;
  hi_ = spec.box.hi;
  parent_.clear();
  pattern_.clear();

  for (std::size_t i = 0; i < n_real; ++i) {
    // Per axis, the reflections this particle needs: none, or across the near wall(s).
    std::array<std::array<ReflectionPattern, 3>, Dim> options{};
    std::array<int, Dim> n_options{};
    std::size_t combinations = 1;
    for (int k = 0; k < Dim; ++k) {
      options[k][0] = 0;
      n_options[k] = 1;
      const double distance[2] = {particles.x[i][k] - lo_[k], hi_[k] - particles.x[i][k]};
      for (int side = 0; side < 2; ++side) {
        if (!spec.is_wall(k, side)) continue;
        if (distance[side] < 0.0) {
          throw std::invalid_argument("wall ghosts: particle id " + std::to_string(particles.id[i])
                                      + " lies outside the " + (side == 0 ? "lower" : "upper")
                                      + " wall of axis " + std::to_string(k)
                                      + " (reflect it first)");
        }
        if (distance[side] < reach) options[k][n_options[k]++] = reflect_bit(k, side);
      }
      combinations *= static_cast<std::size_t>(n_options[k]);
    }
    // Every combination except "no reflection" (c = 0): single, double and triple mirrors.
    for (std::size_t c = 1; c < combinations; ++c) {
      std::size_t rest = c;
      ReflectionPattern pattern = 0;
      for (int k = 0; k < Dim; ++k) {
        pattern |= options[k][rest % static_cast<std::size_t>(n_options[k])];
        rest /= static_cast<std::size_t>(n_options[k]);
      }
      parent_.push_back(i);
      pattern_.push_back(pattern);
    }
  }
  particles.resize(n_real + parent_.size());
  update(particles, n_real);
  return parent_.size();
}

template <int Dim>
void WallGhosts<Dim>::update(ParticleSet<Dim>& particles, std::size_t n_real) const {
  const std::size_t n_ghosts = parent_.size();
  if (particles.size() != n_real + n_ghosts) {
    throw std::logic_error("wall ghosts: particle count changed since make()");
  }
  // Field-major copy of every field, then the reflections of the vector fields.
  particles.for_each_field([&](auto& field) {
    for (std::size_t g = 0; g < n_ghosts; ++g) field[n_real + g] = field[parent_[g]];
  });
  for (std::size_t g = 0; g < n_ghosts; ++g) {
    const std::size_t i = n_real + g;
    const ReflectionPattern pattern = pattern_[g];
    for (int k = 0; k < Dim; ++k) {
      const bool lower = (pattern & reflect_bit(k, 0)) != 0;
      const bool upper = (pattern & reflect_bit(k, 1)) != 0;
      if (!lower && !upper) continue;
      const double face = lower ? lo_[k] : hi_[k];
      particles.x[i][k] = 2.0 * face - particles.x[i][k];
      particles.v[i][k] = -particles.v[i][k];
      particles.a[i][k] = -particles.a[i][k];
    }
    particles.id[i] = wall_ghost_id(particles.id[parent_[g]], pattern);
  }
}

template class WallGhosts<1>;
template class WallGhosts<2>;
template class WallGhosts<3>;

}  // namespace shockbench::solver
