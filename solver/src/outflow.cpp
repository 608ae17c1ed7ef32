#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/outflow.hpp>
#include <shockbench/solver/parameter_check.hpp>

namespace shockbench::solver {

template <int Dim>
OutflowBoundary<Dim>::OutflowBoundary(const OutflowSpec<Dim>& spec) : spec_(spec) {
  require_parameter(spec_.axis >= 0 && spec_.axis < Dim, "OutflowSpec.axis", "0 .. Dim - 1",
                    spec_.axis);
  require_parameter(spec_.side == 0 || spec_.side == 1, "OutflowSpec.side",
                    "0 (lower) or 1 (upper)", spec_.side);
  require_parameter(std::isfinite(spec_.face), "OutflowSpec.face", "finite", spec_.face);
  require_parameter(spec_.margin >= 0.0 && std::isfinite(spec_.margin), "OutflowSpec.margin",
                    "finite and >= 0", spec_.margin);
  require_parameter(spec_.row_spacing >= 0.0 && std::isfinite(spec_.row_spacing),
                    "OutflowSpec.row_spacing", "finite and >= 0", spec_.row_spacing);
  for (int k = 0; k < Dim; ++k) {
    require_parameter(std::isfinite(spec_.slope[k]), "OutflowSpec.slope", "finite", spec_.slope[k]);
  }
  sign_ = spec_.side == 1 ? 1.0 : -1.0;
  exit_ = spec_.face + sign_ * spec_.margin;
}

template <int Dim>
double OutflowBoundary<Dim>::layer(double reach) const {
  require_parameter(reach > 0.0 && std::isfinite(reach), "outflow ghost reach", "finite and > 0",
                    reach);
  if (spec_.row_spacing == 0.0) return reach;
  // Round-off in reach / row_spacing must not add a whole row: 1e-9 of a row is "exact".
  const double rows = std::ceil(reach / spec_.row_spacing - 1e-9);
  return std::max(rows, 1.0) * spec_.row_spacing;
}

template <int Dim>
BoundaryFlux<Dim> OutflowBoundary<Dim>::remove(ParticleSet<Dim>& particles, std::size_t n_real) {
  if (n_real > particles.size()) {
    throw std::invalid_argument("outflow remove: n_real exceeds the particle count");
  }
  BoundaryFlux<Dim> removed;
  keep_.resize(n_real);
  for (std::size_t i = 0; i < n_real; ++i) {
    keep_[i] = beyond(particles.x[i]) ? 0 : 1;
    if (keep_[i] == 0) removed.add(particles.m[i], particles.v[i], particles.u[i]);
  }
  const std::size_t kept = n_real - removed.particles;
  if (removed.particles > 0) {
    // Stable in-place compaction of every field (a kept particle only ever moves down).
    particles.for_each_field([&](auto& field) {
      std::size_t w = 0;
      for (std::size_t i = 0; i < n_real; ++i) {
        if (keep_[i] != 0) field[w++] = field[i];
      }
    });
  }
  particles.resize(kept);  // shrinking never reallocates
  return removed;
}

template <int Dim>
std::size_t OutflowBoundary<Dim>::make_ghosts(ParticleSet<Dim>& particles, std::size_t n_real,
                                              double reach,
                                              const std::function<bool(const Vec<Dim>&)>& accept) {
  if (n_real > particles.size()) {
    throw std::invalid_argument("outflow ghosts: n_real exceeds the particle count");
  }
  const double L = layer(reach);
  for (int k = 0; k < Dim; ++k) {
    const double t = L * spec_.slope[k];  // rounded to whole rows, so a lattice continues
    shift_[k] = spec_.row_spacing > 0.0 ? spec_.row_spacing * std::round(t / spec_.row_spacing) : t;
  }
  shift_[spec_.axis] = sign_ * L;
  parent_.clear();
  const int axis = spec_.axis;
  for (std::size_t i = 0; i < n_real; ++i) {
    // Strictly inside L: a parent at exactly L would land on a real particle at the plane.
    // A particle beyond the plane (it crossed during a step; the next remove() takes it) is no
    // parent: its copy would land among the layer's own.
    const double distance = sign_ * (exit_ - particles.x[i][axis]);
    if (!(distance >= 0.0 && distance < L)) continue;
    if (accept && !accept(particles.x[i] + shift_)) continue;
    parent_.push_back(i);
  }
  offset_ = particles.size();
  particles.resize(offset_ + parent_.size());
  update(particles);
  return parent_.size();
}

template <int Dim>
void OutflowBoundary<Dim>::update(ParticleSet<Dim>& particles) const {
  const std::size_t n = parent_.size();
  if (particles.size() < offset_ + n) {
    throw std::logic_error("outflow update: the ghost block is no longer in the particle set");
  }
  particles.for_each_field([&](auto& field) {
    for (std::size_t g = 0; g < n; ++g) field[offset_ + g] = field[parent_[g]];
  });
  for (std::size_t g = 0; g < n; ++g) {
    const std::size_t i = offset_ + g;
    particles.x[i] += shift_;
    particles.id[i] = outflow_ghost_id(particles.id[parent_[g]]);
  }
}

template class OutflowBoundary<1>;
template class OutflowBoundary<2>;
template class OutflowBoundary<3>;

}  // namespace shockbench::solver
