#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/kernels/curvilinear_table.hpp>

namespace shockbench::solver {

namespace {

// K_uv by a central difference of the exact K_u along v; K_u is C1 or smoother in v, the step
// 1e-5 v keeps truncation and round-off near 1e-10 of K_u.
double cross_derivative(const RadialProfile& p, int dim, double u, double v) {
  if (u == 0.0 || v == 0.0) return 0.0;  // K is even in u and in v
  const double step = std::min(1e-5 * std::max(1.0, v), 0.25 * v);
  return (curvilinear_integral(p, dim, u, v + step).k_u
          - curvilinear_integral(p, dim, u, v - step).k_u)
         / (2.0 * step);
}

bool whole(double x) {
  return std::abs(x - std::round(x)) < 1e-9;
}

}  // namespace

CurvilinearTable::CurvilinearTable(const RadialProfile& p, int cartesian_dim, TableResolution r)
    : support_(p.support),
      power_(cartesian_dim - 1),
      cells_per_h_(r.cells_per_h),
      far_cells_(r.far_cells),
      nu_(static_cast<int>(std::round(p.support * r.cells_per_h))) {
  if (cartesian_dim != 2 && cartesian_dim != 3) {
    throw std::invalid_argument("CurvilinearTable: the Cartesian dimension must be 2 or 3");
  }
  if (r.cells_per_h < 2 || r.far_cells < 2) {
    throw std::invalid_argument("CurvilinearTable: at least 2 cells per h and 2 far cells");
  }
  for (const double b : p.breakpoints) {
    if (!whole(b * r.cells_per_h)) {
      throw std::invalid_argument("CurvilinearTable: breakpoint " + std::to_string(b)
                                  + " is not a node at " + std::to_string(r.cells_per_h)
                                  + " cells per h");
    }
  }
  // Rows in parallel (each node is independent, so the table does not depend on the thread
  // count); called from inside a parallel region this runs on that thread alone.
  const double du = 1.0 / cells_per_h_;
  near_.resize(static_cast<std::size_t>(nu_ + 1) * (nu_ + 1));
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i <= nu_; ++i) {
    for (int j = 0; j <= nu_; ++j) {
      const double u = i * du, v = j * du;
      const CurvilinearValue k = curvilinear_integral(p, cartesian_dim, u, v);
      near_[i * (nu_ + 1) + j] = {k.k, i == 0 ? 0.0 : k.k_u * du, j == 0 ? 0.0 : k.k_v * du,
                                  cross_derivative(p, cartesian_dim, u, v) * du * du};
    }
  }
  const double dx = 1.0 / far_cells_;
  far_.resize(static_cast<std::size_t>(nu_ + 1) * (far_cells_ + 1));
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i <= nu_; ++i) {
    const double u = i * du;
    // x = 0: the limit, even in x.
    const CurvilinearValue limit = curvilinear_far_limit(p, cartesian_dim, u);
    far_[i * (far_cells_ + 1)] = {limit.k, i == 0 ? 0.0 : limit.k_u * du, 0.0, 0.0};
    for (int j = 1; j <= far_cells_; ++j) {
      const double x = j * dx, v = support_ / x;
      const CurvilinearValue k = curvilinear_integral(p, cartesian_dim, u, v);
      const double k_uv = cross_derivative(p, cartesian_dim, u, v);
      const double vk = std::pow(v, power_), dvk = power_ * vk / v;
      const double dv_dx = -v * v / support_;
      far_[i * (far_cells_ + 1) + j] = {vk * k.k, i == 0 ? 0.0 : vk * k.k_u * du,
                                        (dvk * k.k + vk * k.k_v) * dv_dx * dx,
                                        (dvk * k.k_u + vk * k_uv) * dv_dx * dx * du};
    }
  }
}

}  // namespace shockbench::solver
