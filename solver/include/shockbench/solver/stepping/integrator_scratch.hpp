#pragma once
// The values an integrator keeps within one step (the start-of-step x, v, u of the reals); they
// never survive a step, but must follow a sort of the reals made inside it.

#include <cstddef>
#include <span>
#include <vector>

#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

// Reorders one per-particle column like the particles: entry k becomes the old entry order[k].
template <typename T>
void permute_column(std::vector<T>& values, std::span<const std::size_t> order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  values.swap(out);
}

template <int Dim>
struct IntegratorScratch {
  std::vector<Vec<Dim>> x0, v0;
  std::vector<double> u0;

  // Reorders every column that holds one value per real particle (n_real) like the particles:
  // entry k becomes the old entry order[k].
  void follow(std::span<const std::size_t> order, std::size_t n_real) {
    if (x0.size() == n_real) permute_column(x0, order);
    if (v0.size() == n_real) permute_column(v0, order);
    if (u0.size() == n_real) permute_column(u0, order);
  }
  void clear() {
    x0.clear();
    v0.clear();
    u0.clear();
  }
};

}  // namespace shockbench::solver
