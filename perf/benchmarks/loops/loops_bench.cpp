// The two pair loops of a step, per variant: the density pass with its h iteration
// (compute_density: summation density, Newton-Raphson on h, Omega, div v, curl v) and the force
// pass (compute_forces: momentum, energy, viscosity, conductivity, signal velocity), on the 3D
// Sedov lattice of the speed target (55^3 = 166375 particles, ~58 neighbours) and a 2D Sedov
// lattice (401^2 = 160801 particles, ~18 neighbours), both periodic. The states are the cases'
// own with a random velocity added (perf/benchmarks/common/case_state.hpp) so the viscosity branch
// runs.
//
// The lists are built once with the driver's Verlet skin (0.15) by the cell list (their cost is
// the neighbour suite's). Before each density pass h is moved by +-0.3 % from its converged value,
// a step's typical change, so the h iteration does its usual 2-3 sums per particle.
//
// Checks: every density pass must converge every particle within the list's reach and partition
// the box volume (sum m/rho = V to 1e-2); every force pass must conserve momentum
// (|sum m a| <= 1e-9 sum m |a|: the pair terms are antisymmetric) and give a time step > 0.
//
// Counters: s_per_particle, h_iterations_per_particle (density). One thread unless
// OMP_NUM_THREADS says otherwise. Report medians of repetitions.

#include <cmath>
#include <memory>
#include <string>

#include "common/case_state.hpp"
#include <benchmark/benchmark.h>
#include <omp.h>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/hydro/time_step.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>

namespace shockbench::perf {
namespace {

constexpr double kHPerturbation = 3e-3;  // relative change of h before each density pass

template <int Dim>
struct LoopState {
  std::string key;
  solver::ParticleSet<Dim> p;
  solver::Box<Dim> box;
  solver::Scheme scheme;
  solver::NeighbourList list;
  std::vector<double> reach, h_converged;
  solver::DensityWorkspace<Dim> density_work;
  solver::ForceWorkspace<Dim> force_work;

  void perturb_h() {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.h[i] = h_converged[i] * (i % 2 ? 1.0 + kHPerturbation : 1.0 - kHPerturbation);
    }
  }
};

// One state alive at a time; the benchmarks of one variant run back to back.
template <int Dim>
LoopState<Dim>& state_for(const std::string& variant) {
  static std::unique_ptr<LoopState<Dim>> slot;
  if (slot && slot->key == variant) return *slot;
  slot.reset();
  auto s = std::make_unique<LoopState<Dim>>();
  auto prepared =
      prepare_state<Dim>("sedov", Dim == 3 ? kSedovResolution3D : kSedovResolution2D, variant);
  s->key = variant;
  s->p = std::move(prepared.initial.particles);
  s->box = prepared.initial.boundary.box;
  s->scheme = prepared.settings.scheme;
  const double skin = prepared.settings.options.skin;
  const double support = solver::support_of(s->scheme.kernel);
  solver::CellList<Dim> cells(support, skin);
  cells.build(s->p, s->box);
  cells.sort_by_cell(s->p);
  cells.neighbours(s->list);
  solver::fill_reach(s->p, support * (1.0 + skin), s->p.size(), s->reach);
  const std::size_t n = s->p.size();
  solver::initialise_switches(s->p, n, s->scheme);
  if (!solver::compute_density(s->p, n, s->list, s->reach, s->box, s->scheme, s->density_work)
           .complete()) {
    throw std::runtime_error("loops: h outgrew the lists of the initial state");
  }
  s->h_converged = s->p.h;
  solver::apply_equation_of_state(s->p, solver::IdealGas{s->scheme.gamma}, 0, n);
  solver::update_switches(s->p, n, 0.0, s->scheme);
  slot = std::move(s);
  return *slot;
}

void set_rates(benchmark::State& state, std::size_t n) {
  using benchmark::Counter;
  state.counters["particles"] = double(n);
  state.counters["s_per_particle"] =
      Counter(double(n), Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["threads"] = omp_get_max_threads();
}

template <int Dim>
void DensityPass(benchmark::State& state, const std::string& variant) {
  LoopState<Dim>& s = state_for<Dim>(variant);
  const std::size_t n = s.p.size();
  std::size_t iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    s.perturb_h();
    state.ResumeTiming();
    const solver::DensityReport report =
        solver::compute_density(s.p, n, s.list, s.reach, s.box, s.scheme, s.density_work);
    if (report.updated != n || !report.complete()) {
      state.SkipWithError("density pass incomplete");
      return;
    }
    iterations += report.iterations;
    benchmark::DoNotOptimize(s.p.rho.data());
  }
  const double volume = volume_error(s.p, n, s.box);
  state.counters["volume_error"] = volume;
  if (!(volume < 1e-2)) {
    state.SkipWithError(("sum m/rho off the box volume by " + std::to_string(volume)).c_str());
    return;
  }
  state.counters["h_iterations_per_particle"] =
      double(iterations) / (double(n) * double(state.iterations()));
  set_rates(state, n);
}

template <int Dim>
void ForcePass(benchmark::State& state, const std::string& variant) {
  LoopState<Dim>& s = state_for<Dim>(variant);
  const std::size_t n = s.p.size();
  double dt = 0.0;
  for (auto _ : state) {
    solver::compute_forces(s.p, n, s.list, s.box, s.scheme, s.force_work);
    dt = solver::time_step(s.p, n, s.force_work.v_sig, s.scheme).dt;
    benchmark::DoNotOptimize(dt);
  }
  solver::Vec<Dim> total = solver::Vec<Dim>::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    total += s.p.m[i] * s.p.a[i];
    scale += s.p.m[i] * s.p.a[i].norm();
  }
  const double imbalance = total.norm() / scale;
  state.counters["momentum_imbalance"] = imbalance;
  if (!(dt > 0.0) || !(imbalance <= 1e-9)) {
    state.SkipWithError(
        ("time step " + std::to_string(dt) + ", |sum m a| / sum m|a| " + std::to_string(imbalance))
            .c_str());
    return;
  }
  set_rates(state, n);
}

const bool registered = [] {
  for (const std::string& variant : benchmark_variants()) {
    // Process CPU time: robust against other jobs at one thread (judge more threads by real time).
    benchmark::RegisterBenchmark(("DensityPass/sedov/3D/" + variant).c_str(),
                                 [variant](benchmark::State& s) { DensityPass<3>(s, variant); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("ForcePass/sedov/3D/" + variant).c_str(),
                                 [variant](benchmark::State& s) { ForcePass<3>(s, variant); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
  }
  for (const std::string& variant : benchmark_variants()) {
    benchmark::RegisterBenchmark(("DensityPass/sedov/2D/" + variant).c_str(),
                                 [variant](benchmark::State& s) { DensityPass<2>(s, variant); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("ForcePass/sedov/2D/" + variant).c_str(),
                                 [variant](benchmark::State& s) { ForcePass<2>(s, variant); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
  }
  return true;
}();

}  // namespace
}  // namespace shockbench::perf
