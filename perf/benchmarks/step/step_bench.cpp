// One full step of the driver (Simulation<Dim>::step: boundary crossings, the neighbour rebuild
// when the skin is used up, the density pass with its h iteration, equation of state, switches,
// the force pass and the integration) per variant, on the 3D Sedov lattice of the speed target
// (55^3 = 166375 particles, ~58 neighbours within 2h) and on the 2D Sod tube (walls: the step
// also makes the wall ghosts). The states are the cases' own (as `shockbench run` builds them),
// with a random velocity added (perf/benchmarks/common/case_state.hpp) so the viscosity branch
// runs.
//
// FullStep: consecutive steps as a run takes them (the lists are rebuilt when the Verlet skin is
// used up; counter rebuilds_per_step). FullStepRebuild: every step rebuilds (sort by cell, cell
// list, lists), the cost of a step right after an output or of a run whose particles move fast.
//
// Every benchmark checks its result: each step must advance time, and after the loop the
// summation density must partition the box volume (sum m/rho = V to 1e-2) and the energy must be
// conserved to 1e-2 over the run so far (the 3D Sedov blast's first steps leave ~3e-4; a step
// that skipped a pass or produced garbage fails both).
//
// Counters: particle_steps_per_s and s_per_particle_step (the target quantity). Threads:
// OMP_NUM_THREADS. Report medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only

#include <cmath>
#include <memory>
#include <string>

#include "common/case_state.hpp"
#include <benchmark/benchmark.h>
#include <omp.h>

#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::perf {
namespace {

template <int Dim>
struct StepState {
  std::string key;
  std::unique_ptr<solver::Simulation<Dim>> sim;
};

// One state alive at a time (a 3D state with its lists is ~200 MB): benchmarks of the same key
// run back to back, so each state is made once.
template <int Dim>
solver::Simulation<Dim>& state_for(const std::string& case_name, double resolution,
                                   const std::string& variant) {
  static StepState<Dim> slot;
  const std::string key = case_name + "/" + variant;
  if (slot.key != key || !slot.sim) {
    slot.sim.reset();
    std::vector<std::string> overrides;
    if (case_name == "sod") {
      overrides.push_back("InitialConditions:transverse_rows="
                          + std::to_string(kSodTransverseRows2D));
    }
    auto prepared = prepare_state<Dim>(case_name, resolution, variant, overrides);
    slot.sim = std::make_unique<solver::Simulation<Dim>>(
        std::move(prepared.initial.particles), prepared.initial.boundary, prepared.settings.scheme,
        prepared.settings.options);
    // A few steps first: the first rebuilds allocate, and the switches leave their start values.
    for (int k = 0; k < 3; ++k) slot.sim->step(1e30);
    slot.key = key;
  }
  return *slot.sim;
}

template <int Dim>
void run_steps(benchmark::State& state, const std::string& case_name, double resolution,
               const std::string& variant, bool rebuild_every_step) {
  solver::Simulation<Dim>& sim = state_for<Dim>(case_name, resolution, variant);
  const std::size_t n = sim.n_real();
  const std::size_t rebuilds_before = sim.neighbour_rebuilds();
  std::int64_t steps = 0;
  for (auto _ : state) {
    if (rebuild_every_step) sim.sync_point();
    const double before = sim.time();
    const solver::StepReport report = sim.step(1e30);
    if (!(report.dt > 0.0) || !(sim.time() > before)) {
      state.SkipWithError("the step did not advance time");
      return;
    }
    ++steps;
    benchmark::DoNotOptimize(sim.particles().x.data());
  }
  const double volume = volume_error(sim.particles(), n, sim.box_faces().box);
  const double energy = std::abs(sim.worst_errors().energy);
  state.counters["volume_error"] = volume;
  state.counters["energy_error"] = energy;
  if (!(volume < 1e-2) || !(energy < 1e-2)) {
    state.SkipWithError(("sum m/rho off the box volume by " + std::to_string(volume)
                         + " or energy error " + std::to_string(energy))
                            .c_str());
    return;
  }
  using benchmark::Counter;
  state.counters["particles"] = double(n);
  state.counters["neighbours_per_particle"] = sim.mean_neighbours();
  state.counters["rebuilds_per_step"] =
      double(sim.neighbour_rebuilds() - rebuilds_before) / double(std::max<std::int64_t>(steps, 1));
  state.counters["particle_steps_per_s"] = Counter(double(n), Counter::kIsIterationInvariantRate);
  state.counters["s_per_particle_step"] =
      Counter(double(n), Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["threads"] = omp_get_max_threads();
}

void register_all() {
  struct Problem {
    std::string name;  // benchmark name part
    std::string case_name;
    int dim;
    double resolution;
  };
  const Problem problems[] = {{"sedov/3D", "sedov", 3, kSedovResolution3D},
                              {"sod/2D", "sod", 2, kSodResolution2D}};
  for (const Problem& problem : problems) {
    for (const std::string& variant : benchmark_variants()) {
      for (const bool rebuild : {false, true}) {
        const std::string name =
            std::string(rebuild ? "FullStepRebuild/" : "FullStep/") + problem.name + "/" + variant;
        auto fn = [problem, variant, rebuild](benchmark::State& state) {
          if (problem.dim == 3) {
            run_steps<3>(state, problem.case_name, problem.resolution, variant, rebuild);
          } else {
            run_steps<2>(state, problem.case_name, problem.resolution, variant, rebuild);
          }
        };
        // Process CPU time: robust against other jobs on the machine at one thread; at more
        // threads it sums the threads, so judge those by real time.
        benchmark::RegisterBenchmark(name.c_str(), fn)
            ->Unit(benchmark::kMillisecond)
            ->MeasureProcessCPUTime();
      }
    }
  }
}

const bool registered = [] {
  register_all();
  return true;
}();

}  // namespace
}  // namespace shockbench::perf
