// Sampling and construction cost of the exact Riemann solution (reference/riemann.hpp).
// Doubles go to DoNotOptimize as const references: the non-const overload's "+m,r" asm
// constraint is miscompiled by GCC 12 for doubles (google/benchmark issue #903, GCC bug 92597)
// and returned garbage here.

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include <shockbench/reference/riemann.hpp>

namespace {

using shockbench::reference::RiemannProblem;
using shockbench::reference::RiemannSolution;

// Sod's problem (Toro test 1) on [0, 1], x0 = 0.5, at t = 0.2: all waves are inside the domain,
// so the mean density is the initial one, (1 + 0.125) / 2 = 0.5625. Argument "shuffled": the
// positions in order (0) or shuffled (1), i.e. predictable or unpredictable branches.
void BM_RiemannSampleSod(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RiemannSolution solution(RiemannProblem{1.4, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.5});
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
  }
  if (state.range(1) != 0) std::shuffle(x.begin(), x.end(), std::mt19937_64(42));
  const double t = 0.2;
  double mean = 0.0;
  for (auto _ : state) {
    double sum = 0.0;
    for (double xi : x) sum += solution.state(xi, t).rho;
    benchmark::DoNotOptimize(std::as_const(sum));
    mean = sum / static_cast<double>(n);
  }
  // Midpoint sums of a piecewise smooth profile: error O(1/n) at the jumps.
  if (!(std::abs(mean - 0.5625) < 10.0 / static_cast<double>(n))) {
    state.SkipWithError("mean density differs from the conserved 0.5625");
  }
  state.counters["mean_rho"] = mean;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
}
BENCHMARK(BM_RiemannSampleSod)
    ->ArgsProduct({{1'000'000}, {0, 1}})
    ->ArgNames({"n", "shuffled"})
    ->Unit(benchmark::kMillisecond);

// Construction (validation and the Newton iteration for p*) of Toro's test 5, two shocks.
void BM_RiemannSolveToro5(benchmark::State& state) {
  const RiemannProblem problem{1.4, {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 0.0};
  double p_star = 0.0;
  for (auto _ : state) {
    RiemannProblem p = problem;
    benchmark::DoNotOptimize(p);
    const RiemannSolution solution(p);
    p_star = solution.p_star();
    benchmark::DoNotOptimize(std::as_const(p_star));
  }
  // Toro (2009) Table 4.3: p* = 1691.64 for test 5 (printed digits; see riemann_test.cpp).
  if (!(std::abs(p_star - 1691.64) < 0.01)) state.SkipWithError("p* differs from Toro's 1691.64");
  state.counters["p_star"] = p_star;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_RiemannSolveToro5);

}  // namespace
