#pragma once
// Particle sets of the neighbour-search benchmarks: a perturbed lattice in the unit box, h = 1.2
// dx with support 2h, in lattice or random memory order, periodic or open; and a thin slab.
// Each set is made once per process and shared by the benchmarks that time it.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <benchmark/benchmark.h>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::perf {

inline constexpr double kSupport = 2.0;       // cubic spline support in units of h
inline constexpr double kHOverDx = 1.2;       // smoothing length over lattice spacing
inline constexpr double kPerturbation = 0.2;  // uniform jitter of each coordinate, in dx

enum class Order { lattice = 0, random = 1, sorted = 2 };  // memory order of the particles
enum class Shape { cube = 0, slab = 1 };  // slab: 8 lattice layers across z (3D only)

template <int Dim>
struct Fixture {
  solver::ParticleSet<Dim> particles;  // only x and h are filled: all the search reads
  solver::Box<Dim> box;
  double dx = 0.0;
  // Pairs (i, j) with i != j of the exact neighbour rule, from an independent method (nanoflann
  // for open boxes, the cell list in lattice order for periodic ones): every benchmark of this
  // set must find exactly this many.
  std::size_t reference_pairs = 0;
};

// Mean neighbours of a particle in an infinite lattice: the volume of the support sphere.
template <int Dim>
double expected_neighbours() {
  const double r = kSupport * kHOverDx;
  return Dim == 1
             ? 2.0 * r
             : (Dim == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r);
}

// Perturbed lattice of about n particles (positions stay inside the box).
template <int Dim>
Fixture<Dim> make_lattice(std::size_t n, Order order, bool periodic, Shape shape) {
  std::array<int, Dim> side{};
  side.fill(static_cast<int>(std::lround(std::pow(double(n), 1.0 / Dim))));
  if (shape == Shape::slab && Dim == 3) {
    side.fill(static_cast<int>(std::lround(std::sqrt(double(n) / 8.0))));
    side[Dim - 1] = 8;
  }
  Fixture<Dim> f;
  f.dx = 1.0 / side[0];
  std::size_t total = 1;
  for (int k = 0; k < Dim; ++k) {
    total *= std::size_t(side[k]);
    f.box.lo[k] = 0.0;
    f.box.hi[k] = side[k] * f.dx;
    f.box.periodic[k] = periodic;
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> jitter(-kPerturbation, kPerturbation);
  auto& p = f.particles;
  p.x.resize(total);
  p.h.assign(total, kHOverDx * f.dx);
  for (std::size_t i = 0; i < total; ++i) {
    std::size_t rest = i;
    for (int k = 0; k < Dim; ++k) {
      p.x[i][k] = (double(rest % std::size_t(side[k])) + 0.5 + jitter(rng)) * f.dx;
      rest /= std::size_t(side[k]);
    }
  }
  if (order != Order::lattice) std::shuffle(p.x.begin(), p.x.end(), rng);
  return f;
}

// Applies a permutation to the fields a fixture fills.
template <int Dim>
void permute_xh(solver::ParticleSet<Dim>& p, std::span<const std::size_t> order) {
  std::vector<solver::Vec<Dim>> x(order.size());
  std::vector<double> h(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    x[k] = p.x[order[k]];
    h[k] = p.h[order[k]];
  }
  p.x.swap(x);
  p.h.swap(h);
}

// Fails the benchmark unless `pairs` is the fixture's reference count and the mean number of
// neighbours lies within the expected range.
template <int Dim>
bool check_pairs(benchmark::State& state, const Fixture<Dim>& f, std::size_t pairs) {
  const double n = double(f.particles.size());
  const double mean = double(pairs) / n;
  const double expected = expected_neighbours<Dim>();
  state.counters["neighbours_per_particle"] = mean;
  if (pairs != f.reference_pairs) {
    state.SkipWithError(("pair count " + std::to_string(pairs) + " differs from the reference "
                         + std::to_string(f.reference_pairs))
                            .c_str());
    return false;
  }
  // Open boxes and slabs lose neighbours near the faces; a periodic lattice keeps them all.
  // (A lattice has 20 points within 2.4 dx in 2D, 56 in 3D, against areas 18.1 and 57.9.)
  const double low = f.box.periodic[0] ? 0.9 : 0.6;
  if (!(mean > low * expected && mean < 1.15 * expected)) {
    state.SkipWithError(("mean neighbours " + std::to_string(mean) + " outside the range around "
                         + std::to_string(expected))
                            .c_str());
    return false;
  }
  return true;
}

// Per-particle and per-neighbour rates, and the time per particle.
inline void set_rates(benchmark::State& state, std::size_t particles, std::size_t pairs) {
  using benchmark::Counter;
  state.counters["particles"] = double(particles);
  state.counters["particles_per_s"] =
      Counter(double(particles), Counter::kIsIterationInvariantRate);
  state.counters["neighbours_per_s"] = Counter(double(pairs), Counter::kIsIterationInvariantRate);
  state.counters["s_per_particle"] =
      Counter(double(particles), Counter::kIsIterationInvariantRate | Counter::kInvert);
}

}  // namespace shockbench::perf
