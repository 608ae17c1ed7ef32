// Kernel value and gradient per pair, every kernel in every dimension: the inner loop of the
// density and force sums without the neighbour search or the physics around it.
//
// Each benchmark takes ~1e4 random separations dx (one array per component, uniform in the ball
// of radius support * h, so r has the distribution of real neighbours), computes r with the
// square root (|dx| in 1D), W, dW/dr and the gradient vector dW/dr dx / r, and stores W and the
// gradient. Counters: pairs/s, pairs evaluated per CPU second, and its inverse time/pair. The
// result is checked once against the separate (unfused) W and dW/dr; a mismatch fails the
// benchmark.
//
//   bench_kernels --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <shockbench/solver/kernels/kernel.hpp>

namespace shockbench::solver {
namespace {

constexpr std::size_t pair_count = 10000;

// Separations as one array per component (structure of arrays), so the loop vectorises.
template <int Dim>
struct Separations {
  std::array<std::vector<double>, Dim> d;
  std::size_t size() const { return d[0].size(); }
};

// Uniform in the open ball of the given radius, by rejection from the cube.
template <int Dim>
Separations<Dim> random_separations(std::size_t n, double radius, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-radius, radius);
  Separations<Dim> s;
  for (auto& c : s.d) c.reserve(n);
  while (s.d[0].size() < n) {
    std::array<double, Dim> x;
    double r2 = 0.0;
    for (auto& xc : x) {
      xc = u(rng);
      r2 += xc * xc;
    }
    if (r2 >= radius * radius) continue;
    for (int c = 0; c < Dim; ++c) s.d[c].push_back(x[c]);
  }
  return s;
}

// Kernel values and gradients from Dim arrays of separations. The floor on r keeps the loop
// branch-free: at r = 0 dW/dr is exactly 0 for every kernel, so the gradient is 0.
template <typename K>
void value_and_gradient(const Separations<K::dim>& s, double h_inv, double* __restrict w,
                        std::array<double*, K::dim> grad) {
  constexpr int dim = K::dim;
  const std::size_t n = s.size();
  std::array<const double*, dim> d;
  for (int c = 0; c < dim; ++c) d[c] = s.d[c].data();
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    double r;
    if constexpr (dim == 1) {
      r = std::abs(d[0][i]);
    } else {
      double r2 = 0.0;
      for (int c = 0; c < dim; ++c) r2 += d[c][i] * d[c][i];
      r = std::sqrt(r2);
    }
    const KernelSample k = K::W_and_dWdr(r, h_inv);
    const double g = k.dwdr / std::max(r, 1e-300);
    w[i] = k.w;
    for (int c = 0; c < dim; ++c) grad[c][i] = g * d[c][i];
  }
}

// Largest error of the benchmarked loop against the separate W and dW/dr, relative to the
// largest value and slope: the benchmark fails if it is not round-off.
template <typename K>
double check_error(const Separations<K::dim>& s, double h, const std::vector<double>& w,
                   const std::array<std::vector<double>, K::dim>& grad) {
  const double w_scale = K::W(0.0, h);
  double g_scale = 0.0, err_w = 0.0, err_g = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double r2 = 0.0;
    for (int c = 0; c < K::dim; ++c) r2 += s.d[c][i] * s.d[c][i];
    const double r = std::sqrt(r2);
    err_w = std::max(err_w, std::abs(w[i] - K::W(r, h)));
    const double dwdr = K::dWdr(r, h);
    g_scale = std::max(g_scale, std::abs(dwdr));
    for (int c = 0; c < K::dim; ++c) {
      const double ref = r > 0.0 ? dwdr * s.d[c][i] / r : 0.0;
      err_g = std::max(err_g, std::abs(grad[c][i] - ref));
    }
  }
  return std::max(err_w / w_scale, err_g / g_scale);
}

template <typename K>
void bm_value_and_gradient(benchmark::State& state) {
  const double h = 0.7;
  const Separations<K::dim> s = random_separations<K::dim>(pair_count, K::support * h, 12345);
  std::vector<double> w(pair_count);
  std::array<std::vector<double>, K::dim> grad;
  std::array<double*, K::dim> grad_ptr;
  for (int c = 0; c < K::dim; ++c) {
    grad[c].assign(pair_count, 0.0);
    grad_ptr[c] = grad[c].data();
  }
  for (auto _ : state) {
    value_and_gradient<K>(s, 1.0 / h, w.data(), grad_ptr);
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(grad_ptr);
    benchmark::ClobberMemory();
  }
  const double error = check_error<K>(s, h, w, grad);
  if (!(error < 1e-12)) {
    state.SkipWithError(("result differs from W, dW/dr by " + std::to_string(error)).c_str());
  }
  state.counters["pairs/s"] = benchmark::Counter(double(pair_count) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate);
  state.counters["time/pair"] =
      benchmark::Counter(double(pair_count) * double(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <typename Def>
void register_kernel() {
  const std::string name = "kernel_value_gradient/" + std::string(Def::name) + "/";
  benchmark::RegisterBenchmark((name + "1D").c_str(), bm_value_and_gradient<Kernel<Def, 1>>);
  benchmark::RegisterBenchmark((name + "2D").c_str(), bm_value_and_gradient<Kernel<Def, 2>>);
  benchmark::RegisterBenchmark((name + "3D").c_str(), bm_value_and_gradient<Kernel<Def, 3>>);
}

const bool registered = [] {
  register_kernel<CubicSpline>();
  register_kernel<QuarticSpline>();
  register_kernel<QuinticSpline>();
  register_kernel<WendlandC2>();
  register_kernel<WendlandC4>();
  register_kernel<WendlandC6>();
  return true;
}();

}  // namespace
}  // namespace shockbench::solver
