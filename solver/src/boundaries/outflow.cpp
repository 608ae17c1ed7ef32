#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include <shockbench/solver/boundaries/outflow.hpp>
#include <shockbench/solver/core/parameter_check.hpp>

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
    if (keep_[i] == 0) {
      removed.add(particles.m[i], particles.v[i], particles.u[i]);
      if (departs(particles, i)) depart(particles, i);
    }
  }
  particles.keep_where(keep_);  // the kept reals, in order; erases [n_real, end) too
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
    if (departs(particles, i)) continue;
    if (accept && !accept(particles.x[i] + shift_)) continue;
    parent_.push_back(i);
  }
  copies_ = parent_.size();
  prune_departed(L, accept);
  offset_ = particles.size();
  particles.resize(offset_ + copies_ + departed_.size());
  const std::size_t first = offset_ + copies_;
  std::apply(
      [&](auto... member) {
        ((std::copy((departed_.*member).begin(), (departed_.*member).end(),
                    (particles.*member).begin() + static_cast<std::ptrdiff_t>(first))),
         ...);
      },
      ParticleSet<Dim>::fields());
  for (std::size_t g = 0; g < departed_.size(); ++g) {
    particles.id[first + g] = outflow_ghost_id(departed_.id[g]);
  }
  update(particles);
  return copies_ + departed_.size();
}

template <int Dim>
void OutflowBoundary<Dim>::update(ParticleSet<Dim>& particles) const {
  const std::size_t n = parent_.size();
  if (particles.size() < offset_ + n + departed_.size()) {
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
  for (std::size_t g = 0; g < departed_.size(); ++g) {
    particles.x[offset_ + n + g] = departed_position(g);
  }
}

template <int Dim>
void OutflowBoundary<Dim>::depart(const ParticleSet<Dim>& particles, std::size_t i) {
  departed_.push_back_from(particles, i);
  const std::size_t g = departed_.size() - 1;
  const double p0 = departed_.p[g], rho0 = departed_.rho[g], cs0 = departed_.cs[g];
  if (spec_.far_pressure && sign_ * departed_.v[g][spec_.axis] < cs0 && p0 > 0.0) {
    // Subsonic through the face: the far field's pressure, on the particle's isentrope.
    const double gamma = cs0 * cs0 * rho0 / p0;
    const double p1 = spec_.far_pressure(departed_.x[g]);
    require_parameter(p1 > 0.0 && std::isfinite(p1), "OutflowSpec.far_pressure", "finite and > 0",
                      p1);
    const double rho1 = rho0 * std::pow(p1 / p0, 1.0 / gamma);
    departed_.p[g] = p1;
    departed_.rho[g] = rho1;
    departed_.u[g] = p1 / ((gamma - 1.0) * rho1);
    departed_.cs[g] = std::sqrt(gamma * p1 / rho1);
    // The same mass flux at the far density: the layer beyond the plane is as dense as the far
    // field, which is what the margin's density sums (hence its pressures) see.
    departed_.v[g][spec_.axis] *= rho0 / rho1;
  }
  // Positions are x_ref + v t: x_ref is all a restart needs (departed_state()).
  departed_.x[g] -= time_ * departed_.v[g];
}

template <int Dim>
void OutflowBoundary<Dim>::prune_departed(double L,
                                          const std::function<bool(const Vec<Dim>&)>& accept) {
  keep_.resize(departed_.size());
  for (std::size_t g = 0; g < departed_.size(); ++g) {
    const Vec<Dim> x = departed_position(g);
    keep_[g] = sign_ * (x[spec_.axis] - exit_) < L && (!accept || accept(x)) ? 1 : 0;
  }
  departed_.keep_where(keep_);
}

template <int Dim>
void OutflowBoundary<Dim>::restore_departed(ParticleSet<Dim> departed) {
  departed.check_consistent();
  departed_ = std::move(departed);
}

template class OutflowBoundary<1>;
template class OutflowBoundary<2>;
template class OutflowBoundary<3>;

}  // namespace shockbench::solver
