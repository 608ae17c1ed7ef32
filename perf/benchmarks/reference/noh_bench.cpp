// Sampling the Noh solution: 1e6 radii across [0, 1] at t = 0.6, spherical, gamma = 5/3 (the
// shock is at r = 0.2). One iteration is one full sample of 1e6 points; the summed density is
// checked against the exact mean of rho over [0, 1].

#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include <shockbench/reference/noh.hpp>

namespace {

using shockbench::reference::FlowState;
using shockbench::reference::Geometry;
using shockbench::reference::NohParameters;
using shockbench::reference::NohSolution;

void BM_NohSampleSpherical(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  NohParameters parameters;
  parameters.geometry = Geometry::spherical;
  const NohSolution solution(parameters);
  const double t = 0.6;
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = (i + 0.5) / n;  // midpoints of n equal cells of [0, 1]
  double rho_sum = 0.0;
  for (auto _ : state) {
    rho_sum = 0.0;
    double energy_sum = 0.0;
    for (double x : r) {
      const FlowState s = solution.state(x, t);
      rho_sum += s.rho;
      energy_sum += s.e;
    }
    benchmark::DoNotOptimize(rho_sum);
    benchmark::DoNotOptimize(energy_sum);
  }
  // Exact mean of rho over [0, 1]: 64 * 0.2 + int_0.2^1 (1 + 0.6/r)^2 dr
  //   = 12.8 + 0.8 + 1.2 ln 5 + 0.36 (1/0.2 - 1); the midpoint rule is within 1e-6 of it.
  const double exact = 12.8 + 0.8 + 1.2 * std::log(5.0) + 0.36 * 4.0;
  if (!(std::abs(rho_sum / n - exact) <= 1e-5 * exact)) {
    state.SkipWithError("mean sampled density differs from the exact mean");
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_NohSampleSpherical)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
