// Cost of the SPH passes on a 3D periodic lattice (the Sedov set-up's resolution: 55^3 = 166375
// particles, eta = 1.2, ~58 neighbours within 2h), one thread or all: the density pass with its
// grad-h iteration (h perturbed by +-0.3 % before each pass, as a step's change), and the force
// pass (random velocities, so half the pairs are viscous). The neighbour list is built once from
// lattice offsets with a 10 % skin (its cost belongs to the neighbour-search benchmarks).
// Reported: time per particle (median of repetitions).

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/hydro/time_step.hpp>

namespace sb = shockbench::solver;

namespace {

constexpr double eta = 1.2;
constexpr double skin = 1.1;

struct Lattice {
  sb::ParticleSet<3> p;
  sb::Box<3> box;
  sb::NeighbourList list;
  std::vector<double> reach;
  sb::Scheme scheme;
  sb::DensityWorkspace<3> density_work;
  sb::ForceWorkspace<3> force_work;
  std::vector<double> h_converged;

  explicit Lattice(int n_side) {
    const double dx = 1.0 / n_side;
    const std::size_t n = static_cast<std::size_t>(n_side) * n_side * n_side;
    p.resize(n);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t ix = i % n_side, iy = (i / n_side) % n_side, iz = i / (n_side * n_side);
      p.x[i] = sb::Vec<3>((ix + 0.5) * dx, (iy + 0.5) * dx, (iz + 0.5) * dx);
      p.v[i] = sb::Vec<3>(unit(rng), unit(rng), unit(rng)) * 0.1;
      p.a[i].setZero();
      p.m[i] = dx * dx * dx;
      p.h[i] = eta * dx;
      p.u[i] = 1e-5;
    }
    p.u[n / 2 + n_side / 2 + n_side * n_side / 2] = 1e3;  // the blast particle
    for (int k = 0; k < 3; ++k) box.periodic[k] = true;
    // Lattice offsets within skin * support * h.
    const double radius = skin * 2.0 * eta;  // in units of dx
    const int reach_cells = static_cast<int>(std::ceil(radius));
    std::vector<std::array<int, 3>> offsets;
    for (int a = -reach_cells; a <= reach_cells; ++a)
      for (int b = -reach_cells; b <= reach_cells; ++b)
        for (int c = -reach_cells; c <= reach_cells; ++c)
          if ((a || b || c) && a * a + b * b + c * c < radius * radius)
            offsets.push_back({a, b, c});
    list.offset.resize(n + 1);
    list.index.reserve(n * offsets.size());
    for (std::size_t i = 0; i < n; ++i) {
      const int ix = static_cast<int>(i % n_side), iy = static_cast<int>((i / n_side) % n_side),
                iz = static_cast<int>(i / (n_side * n_side));
      list.offset[i] = list.index.size();
      for (const auto& o : offsets) {
        const int jx = (ix + o[0] + n_side) % n_side, jy = (iy + o[1] + n_side) % n_side,
                  jz = (iz + o[2] + n_side) % n_side;
        list.index.push_back(static_cast<std::uint32_t>(jx + n_side * (jy + n_side * jz)));
      }
    }
    list.offset[n] = list.index.size();
    reach.assign(n, radius * dx);
    sb::initialise_switches(p, n, scheme);
    // Converge once so each benchmarked pass starts from a step-sized perturbation.
    if (!sb::compute_density(p, n, list, reach, box, scheme, density_work).complete()) {
      throw std::runtime_error("lattice list too short");
    }
    h_converged = p.h;
    sb::apply_equation_of_state(p, sb::IdealGas{scheme.gamma}, 0, n);
  }

  void perturb_h() {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.h[i] = h_converged[i] * (i % 2 ? 1.003 : 0.997);
    }
  }
};

Lattice& lattice(int n_side) {
  static std::map<int, std::unique_ptr<Lattice>> instances;
  auto& slot = instances[n_side];
  if (!slot) slot = std::make_unique<Lattice>(n_side);
  return *slot;
}

void BM_DensityPass(benchmark::State& state) {
  Lattice& L = lattice(static_cast<int>(state.range(0)));
  const std::size_t n = L.p.size();
  std::size_t iterations = 0;
  for (auto _ : state) {
    L.perturb_h();
    const sb::DensityReport report =
        sb::compute_density(L.p, n, L.list, L.reach, L.box, L.scheme, L.density_work);
    if (report.updated != n || !report.complete()) state.SkipWithError("density incomplete");
    iterations += report.iterations;
    benchmark::DoNotOptimize(L.p.rho.data());
  }
  state.counters["h_iterations_per_particle"] =
      static_cast<double>(iterations) / (static_cast<double>(n) * state.iterations());
  state.counters["per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate
                                                     | benchmark::Counter::kInvert);
}

void BM_ForcePass(benchmark::State& state) {
  Lattice& L = lattice(static_cast<int>(state.range(0)));
  const std::size_t n = L.p.size();
  for (auto _ : state) {
    sb::compute_forces(L.p, n, L.list, L.box, L.scheme, L.force_work);
    const sb::TimeStep dt = sb::time_step(L.p, n, L.force_work.v_sig, L.scheme);
    if (!(dt.dt > 0.0)) state.SkipWithError("no time step");
    benchmark::DoNotOptimize(dt.dt);
  }
  state.counters["per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate
                                                     | benchmark::Counter::kInvert);
}

void BM_HydroStep(benchmark::State& state) {
  Lattice& L = lattice(static_cast<int>(state.range(0)));
  const std::size_t n = L.p.size();
  for (auto _ : state) {
    L.perturb_h();
    const sb::DensityReport report =
        sb::compute_density(L.p, n, L.list, L.reach, L.box, L.scheme, L.density_work);
    if (!report.complete()) state.SkipWithError("density incomplete");
    sb::apply_equation_of_state(L.p, sb::IdealGas{L.scheme.gamma}, 0, n);
    sb::update_switches(L.p, n, 0.0, L.scheme);
    sb::compute_forces(L.p, n, L.list, L.box, L.scheme, L.force_work);
    const sb::TimeStep dt = sb::time_step(L.p, n, L.force_work.v_sig, L.scheme);
    benchmark::DoNotOptimize(dt.dt);
  }
  state.counters["per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate
                                                     | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_DensityPass)->Arg(20)->Arg(55)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ForcePass)->Arg(20)->Arg(55)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HydroStep)->Arg(20)->Arg(55)->Unit(benchmark::kMillisecond)->UseRealTime();
