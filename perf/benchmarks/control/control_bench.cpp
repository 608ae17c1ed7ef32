// The control benchmarks: how fast this machine is right now, apart from any ShockBench code.
// `shockbench perf record` runs them in every record, so each benchmark's time can be shown both
// raw and divided by the control time of the same run (perf/compare.hpp): on a shared or
// throttled machine a uniform slowdown then shows in the control, not as a regression.
//
// - control/triad: the STREAM triad a = b + s c (McCalpin 1995) over three arrays of 2^23
//   doubles (64 MiB each, 192 MiB in all: far beyond any last-level cache), so it measures memory
//   bandwidth. Bytes counted as STREAM does: 3 x 8 bytes per element.
// - control/dependent_lcg: 2^24 steps of a 64-bit linear congruential generator, each step
//   depending on the one before, so it measures core latency (integer multiply + add) and clock
//   speed, not memory and not vector width.
// Both check their result: the triad sums a (exactly 7 n), the chain is compared with a jump-ahead
// computed by repeated squaring of the affine map (Brown 1994, "Random number generation with
// arbitrary strides"). The code is fixed: changing it breaks the comparability of the history.
//
//   bench_control --benchmark_repetitions=5

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

namespace shockbench::perf {
namespace {

constexpr std::size_t triad_length = std::size_t{1} << 23;
constexpr std::uint64_t chain_steps = std::uint64_t{1} << 24;
// Knuth's MMIX multiplier and increment: full period modulo 2^64.
constexpr std::uint64_t lcg_a = 6364136223846793005ULL;
constexpr std::uint64_t lcg_c = 1442695040888963407ULL;

void triad(double* __restrict a, const double* __restrict b, const double* __restrict c, double s,
           std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

struct TriadArrays {
  std::vector<double> a = std::vector<double>(triad_length, 0.0);
  std::vector<double> b = std::vector<double>(triad_length, 1.0);
  std::vector<double> c = std::vector<double>(triad_length, 2.0);
};

void ControlTriad(benchmark::State& state) {
  // Allocated and first touched once, not in every repetition (192 MiB take a while to fault in).
  static TriadArrays arrays;
  auto& [a, b, c] = arrays;
  for (auto _ : state) {
    benchmark::DoNotOptimize(a.data());
    triad(a.data(), b.data(), c.data(), 3.0, triad_length);
    benchmark::ClobberMemory();
  }
  double sum = 0.0;
  for (double v : a) sum += v;
  // 1 + 3 * 2 = 7 for every element; the sum of 2^23 sevens is exact in double.
  if (sum != 7.0 * static_cast<double>(triad_length)) {
    state.SkipWithError("triad: a != b + 3 c");
    return;
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations())
                          * static_cast<std::int64_t>(3 * sizeof(double) * triad_length));
  state.counters["time/element"] = benchmark::Counter(
      static_cast<double>(triad_length),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

std::uint64_t lcg_chain(std::uint64_t x, std::uint64_t steps) {
  for (std::uint64_t i = 0; i < steps; ++i) x = x * lcg_a + lcg_c;
  return x;
}

// x -> a x + c applied `steps` times, in O(log steps): compose the affine map with itself.
std::uint64_t lcg_jump(std::uint64_t x, std::uint64_t steps) {
  std::uint64_t mult = 1, plus = 0;                  // accumulated map
  std::uint64_t cur_mult = lcg_a, cur_plus = lcg_c;  // the map applied 2^k times
  while (steps) {
    if (steps & 1) {
      mult *= cur_mult;
      plus = plus * cur_mult + cur_plus;
    }
    cur_plus = (cur_mult + 1) * cur_plus;
    cur_mult *= cur_mult;
    steps >>= 1;
  }
  return mult * x + plus;
}

void ControlDependentLcg(benchmark::State& state) {
  const std::uint64_t seed = 12345;
  std::uint64_t x = seed;
  // The chain continues across iterations, so no iteration repeats another and none can be
  // hoisted out of the timing loop.
  for (auto _ : state) {
    x = lcg_chain(x, chain_steps);
    benchmark::DoNotOptimize(std::as_const(x));
  }
  const auto total = static_cast<std::uint64_t>(state.iterations()) * chain_steps;
  if (x != lcg_jump(seed, total)) {
    state.SkipWithError("dependent_lcg: chain differs from its jump-ahead");
    return;
  }
  state.counters["time/step"] = benchmark::Counter(
      static_cast<double>(chain_steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("control/triad", ControlTriad)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("control/dependent_lcg", ControlDependentLcg)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace shockbench::perf
