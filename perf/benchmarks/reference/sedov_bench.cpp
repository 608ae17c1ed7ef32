// Sedov-Taylor sampling cost: 1e6 states at r uniform in [0, 1.2 r_s] after construction
// (spherical, gamma = 1.4), the construction itself, and the direct (root-solved) path.

#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <shockbench/reference/sedov.hpp>

namespace {

using shockbench::reference::FlowState;
using shockbench::reference::Geometry;
using shockbench::reference::SedovParameters;
using shockbench::reference::SedovSolution;

constexpr double kTime = 1.0;

SedovParameters spherical() {
  return SedovParameters{Geometry::spherical, 1.4, 0.851072, 1.0, 0.0};
}

std::vector<double> radii(const SedovSolution& s, std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.2 * s.shock_radius(kTime));
  std::vector<double> r(n);
  for (double& x : r) x = unit(rng);
  return r;
}

// Sums rho + u + p over the samples and counts the samples behind the shock (rho > rho0 or
// inside r_s); the count is checked against the radii themselves.
void check(const SedovSolution& s, const std::vector<double>& r, double sum, std::size_t inside,
           benchmark::State& state) {
  std::size_t expected = 0;
  for (double x : r) expected += x <= s.shock_radius(kTime) ? 1 : 0;
  if (inside != expected || !std::isfinite(sum) || sum <= 0.0) {
    state.SkipWithError("Sedov sampling checksum failed");
  }
}

void BM_SedovState1e6(benchmark::State& state) {
  const SedovSolution s(spherical());
  const std::vector<double> r = radii(s, 1'000'000);
  const double rs = s.shock_radius(kTime);
  double sum = 0.0;
  std::size_t inside = 0;
  for (auto _ : state) {
    sum = 0.0;
    inside = 0;
    for (double x : r) {
      const FlowState q = s.state(x, kTime);
      sum += q.rho + q.u + q.p;
      inside += x <= rs ? (q.e > 0.0 ? 1 : 0) : 0;
    }
    benchmark::DoNotOptimize(sum);
  }
  check(s, r, sum, inside, state);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.size()));
}
BENCHMARK(BM_SedovState1e6)->Unit(benchmark::kMillisecond);

void BM_SedovSample1e6(benchmark::State& state) {  // the batch call: time scales once
  const SedovSolution s(spherical());
  const std::vector<double> r = radii(s, 1'000'000);
  std::vector<FlowState> out(r.size());
  const double rs = s.shock_radius(kTime);
  double sum = 0.0;
  std::size_t inside = 0;
  for (auto _ : state) {
    s.sample(r, kTime, out);
    sum = 0.0;
    inside = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      sum += out[i].rho + out[i].u + out[i].p;
      inside += r[i] <= rs ? (out[i].e > 0.0 ? 1 : 0) : 0;
    }
    benchmark::DoNotOptimize(sum);
  }
  check(s, r, sum, inside, state);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.size()));
}
BENCHMARK(BM_SedovSample1e6)->Unit(benchmark::kMillisecond);

void BM_SedovConstruct(benchmark::State& state) {
  double alpha_sum = 0.0;
  for (auto _ : state) {
    const SedovSolution s(spherical());
    alpha_sum += s.alpha();
    benchmark::DoNotOptimize(alpha_sum);
  }
  // 0.851072 is the energy that gives r_s(1) = 1 (Kamm & Timmes 2007, Table 5)
  const double alpha = alpha_sum / static_cast<double>(state.iterations());
  if (!(std::abs(alpha - 0.851072) < 1e-5)) {
    state.SkipWithError(("alpha is wrong: " + std::to_string(alpha)).c_str());
  }
}
BENCHMARK(BM_SedovConstruct)->Unit(benchmark::kMillisecond);

void BM_SedovStateExact(benchmark::State& state) {  // the root-solved path, for comparison
  const SedovSolution s(spherical());
  const std::vector<double> r = radii(s, 10'000);
  double sum = 0.0;
  std::size_t inside = 0;
  for (auto _ : state) {
    sum = 0.0;
    inside = 0;
    for (double x : r) {
      const FlowState q = s.state_exact(x, kTime);
      sum += q.rho + q.u + q.p;
      inside += x <= s.shock_radius(kTime) ? (q.e > 0.0 ? 1 : 0) : 0;
    }
    benchmark::DoNotOptimize(sum);
  }
  check(s, r, sum, inside, state);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.size()));
}
BENCHMARK(BM_SedovStateExact)->Unit(benchmark::kMillisecond);

}  // namespace
