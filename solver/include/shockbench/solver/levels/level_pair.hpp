#pragma once
// Symmetric pair kernels for particles of different smoothing-length levels (docs/method.md sec. 2
// item 3): a pair (i, j) with h_i != h_j must see one kernel value and one gradient, the same from
// both sides, so that the pair forces are equal and opposite and momentum is conserved exactly
// across a level jump. Two standard choices, both options of the method:
//
//   mean_h          W(r, h_ij) with h_ij = (h_i + h_j) / 2                (one kernel evaluation)
//   kernel_average  [W(r, h_i) + W(r, h_j)] / 2    (Hernquist & Katz 1989, ApJS 70:419)
//
// Either way the pair interacts when r < support * max(h_i, h_j): the neighbour search radius.
// Inside a level (h_i = h_j) both reduce to W(r, h).

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>

#include <shockbench/solver/kernels/kernel.hpp>

namespace shockbench::solver {

enum class PairSmoothing { mean_h, kernel_average };

// Accepts "mean_h", "kernel_average"; throws std::invalid_argument naming the allowed names.
inline PairSmoothing parse_pair_smoothing(std::string_view name) {
  if (name == "mean_h") return PairSmoothing::mean_h;
  if (name == "kernel_average") return PairSmoothing::kernel_average;
  throw std::invalid_argument("pair smoothing '" + std::string(name)
                              + "' is unknown (allowed: mean_h, kernel_average)");
}

inline constexpr std::string_view to_string(PairSmoothing s) {
  return s == PairSmoothing::mean_h ? "mean_h" : "kernel_average";
}

// h_ij = (h_i + h_j) / 2.
inline constexpr double mean_smoothing_length(double h_i, double h_j) {
  return 0.5 * (h_i + h_j);
}

// Radius beyond which the symmetric pair kernel vanishes: support * max(h_i, h_j) (kernel_average)
// or support * h_ij (mean_h); the larger one, the neighbour search radius, is returned for both
// so that a list built once serves either choice.
template <typename K>
constexpr double pair_search_radius(double h_i, double h_j) {
  return K::support * std::max(h_i, h_j);
}

// Symmetric W_ij and dW_ij/dr at separation r >= 0 (units as in Kernel: length^-d and
// length^-(d+1)); the gradient with respect to x_i is dwdr * (x_i - x_j) / r.
template <typename K>
constexpr KernelSample pair_kernel(PairSmoothing smoothing, double r, double h_i, double h_j) {
  if (smoothing == PairSmoothing::mean_h) {
    return K::W_and_dWdr(r, 1.0 / mean_smoothing_length(h_i, h_j));
  }
  const KernelSample a = K::W_and_dWdr(r, 1.0 / h_i);
  const KernelSample b = K::W_and_dWdr(r, 1.0 / h_j);
  return {0.5 * (a.w + b.w), 0.5 * (a.dwdr + b.dwdr)};
}

}  // namespace shockbench::solver
