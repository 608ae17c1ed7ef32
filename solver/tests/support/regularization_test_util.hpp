#pragma once
// Particle sets for the regularization tests: lattices from the level structure, perturbed and
// given random fields with a fixed seed (reproducible), and the domains they live in.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/levels/levels.hpp>
#include <shockbench/solver/regularization/level_nodes.hpp>

namespace shockbench::solver::test {

// A unit-length box on every axis (length `length`), every face of one kind.
template <int Dim>
BoxFaces<Dim> uniform_domain(FaceKind kind, double length = 1.0) {
  std::array<FaceKind, Dim> kinds;
  kinds.fill(kind);
  return BoxFaces<Dim>::with_axes(Vec<Dim>::Zero(), Vec<Dim>::Constant(length), kinds);
}

// Particles on the nodes: m = rho V, h from the level, ids 0, 1, ..., fields zero.
template <int Dim>
ParticleSet<Dim> particles_on_nodes(const LevelNodes<Dim>& nodes, const LevelHierarchy& levels,
                                    double rho) {
  ParticleSet<Dim> p;
  p.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    p.x[i] = nodes.x[i];
    p.m[i] = rho * nodes.volume[i];
    p.rho[i] = rho;
    p.h[i] = levels.h(nodes.level[i]);
    p.level[i] = nodes.level[i];
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

// Moves every particle by up to `amplitude` lattice spacings (h / eta) per axis, uniformly at
// random, keeping it inside the box (wrapped on periodic axes, clamped half a perturbation in from
// other faces), and gives it random m (factor in [0.5, 2]), v (each component in [-1, 1] plus
// `drift`), u in [0.1, 2] and alpha in [0, 1].
template <int Dim>
void perturb(ParticleSet<Dim>& p, const BoxFaces<Dim>& domain, double eta, double amplitude,
             std::uint32_t seed, const Vec<Dim>& drift = Vec<Dim>::Zero()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double spacing = p.h[i] / eta;
    for (int a = 0; a < Dim; ++a) {
      double x = p.x[i][a] + amplitude * spacing * unit(rng);
      if (!domain.box.periodic[a]) {
        x = std::clamp(x, domain.box.lo[a] + 0.01 * spacing, domain.box.hi[a] - 0.01 * spacing);
      }
      p.x[i][a] = x;
      p.v[i][a] = unit(rng) + drift[a];
    }
    p.x[i] = domain.box.wrap(p.x[i]);
    p.m[i] *= std::pow(2.0, unit(rng));
    p.u[i] = 1.05 + 0.95 * unit(rng);
    p.alpha[i] = 0.5 + 0.5 * unit(rng);
  }
}

}  // namespace shockbench::solver::test
