// Cost of the oblique-shock relations: one theta -> beta solve (bracketed Brent plus Newton
// polish), one state_from_beta, and building an ObliqueShock (which solves for the sonic point).
// Each benchmark checks its answer so that it cannot time an empty loop.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <benchmark/benchmark.h>

#include <shockbench/reference/oblique_shock.hpp>

namespace {

using shockbench::reference::ObliqueShock;
using shockbench::reference::ObliqueShockState;
using shockbench::reference::ShockBranch;

constexpr int n_angles = 64;

// Deflections spread over (0, theta_max), the range a wedge case samples.
std::array<double, n_angles> deflections(const ObliqueShock& shock) {
  std::array<double, n_angles> theta{};
  for (int i = 0; i < n_angles; ++i) theta[i] = shock.theta_max() * (i + 0.5) / n_angles;
  return theta;
}

void BM_BetaFromTheta(benchmark::State& state) {
  const ObliqueShock shock(3.0, 1.4);
  const auto theta = deflections(shock);
  const ShockBranch branch = state.range(0) == 0 ? ShockBranch::weak : ShockBranch::strong;
  double worst = 0.0;
  for (auto _ : state) {
    for (double t : theta) {
      const double beta = shock.beta_from_theta(t, branch);
      benchmark::DoNotOptimize(beta);
      worst = std::max(worst, std::abs(shock.theta_from_beta(beta) - t) / t);
    }
  }
  // Outside the timing the answer is checked: every solve must round-trip to 1e-12.
  if (!(worst <= 1e-12)) state.SkipWithError("theta_from_beta(beta_from_theta(theta)) != theta");
  state.SetItemsProcessed(state.iterations() * n_angles);
  state.SetLabel(branch == ShockBranch::weak ? "weak, M = 3" : "strong, M = 3");
}
BENCHMARK(BM_BetaFromTheta)->Arg(0)->Arg(1);

// The solve alone, without the round-trip check inside the loop.
void BM_BetaFromThetaOnly(benchmark::State& state) {
  const ObliqueShock shock(3.0, 1.4);
  const auto theta = deflections(shock);
  double sum = 0.0;
  for (auto _ : state) {
    for (double t : theta) sum += shock.beta_from_theta(t);
    benchmark::DoNotOptimize(sum);
  }
  // Every weak beta lies between the Mach angle and beta_at_theta_max.
  const double per_solve = sum / (static_cast<double>(state.iterations()) * n_angles);
  if (!(per_solve > std::asin(1.0 / 3.0) && per_solve < shock.beta_at_theta_max())) {
    state.SkipWithError("mean beta outside (mu, beta_at_theta_max)");
  }
  state.SetItemsProcessed(state.iterations() * n_angles);
}
BENCHMARK(BM_BetaFromThetaOnly);

void BM_StateFromBeta(benchmark::State& state) {
  const ObliqueShock shock(3.0, 1.4);
  std::array<double, n_angles> beta{};
  const double mu = std::asin(1.0 / 3.0);
  for (int i = 0; i < n_angles; ++i)
    beta[i] = mu + (std::numbers::pi / 2 - mu) * (i + 0.5) / n_angles;
  double sum = 0.0;
  for (auto _ : state) {
    for (double b : beta) {
      const ObliqueShockState s = shock.state_from_beta(b);
      sum += s.p2_p1;
    }
    benchmark::DoNotOptimize(sum);
  }
  // p2/p1 lies between 1 and the normal-shock value 10.33 for every beta.
  const double mean = sum / (static_cast<double>(state.iterations()) * n_angles);
  if (!(mean > 1.0 && mean < 10.34)) state.SkipWithError("mean p2/p1 outside (1, 10.34)");
  state.SetItemsProcessed(state.iterations() * n_angles);
}
BENCHMARK(BM_StateFromBeta);

void BM_Construct(benchmark::State& state) {
  double sum = 0.0;
  for (auto _ : state) {
    const ObliqueShock shock(3.0, 1.4);
    sum += shock.theta_sonic();
    benchmark::DoNotOptimize(sum);
  }
  const double theta_sonic = sum / static_cast<double>(state.iterations());
  if (!(theta_sonic > 0.0 && theta_sonic < ObliqueShock(3.0, 1.4).theta_max())) {
    state.SkipWithError("theta_sonic outside (0, theta_max)");
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Construct);

}  // namespace
