#pragma once
// A table of one dimensionless curvilinear kernel K(u, v) (curvilinear_integrals.hpp;
// docs/method.md sec. 10), built once by direct quadrature and read by bicubic Hermite
// interpolation: nodes hold K, K_u, K_x and K_ux, so the interpolant is C1 and its own exact
// derivatives are the kernel's derivatives (a pair loop's forces are then the gradient of the
// density it sums, as the Lagrangian derivation needs).
//
// Layout, u = |r_i - r_j| / h in [0, s] (K = 0 beyond), nodes u_i = i / cells_per_h:
//   near  v = (r_i + r_j) / h in [0, s], nodes v_j = j / cells_per_h, holding K;
//   far   v >= s, as x = s / v in [0, 1], nodes x_j = j / far_cells, holding v^(d-1) K, which is
//         smooth in x^2 down to x = 0 (v = infinity), where it is the planar limit.
// Every breakpoint of the profile is a node in u and in near v (K is only C2 to C3 across the
// lines u = breakpoint and v = breakpoint, so no cell straddles one).
//
// Reading is thread-safe (const, no state) and allocates nothing.

#include <vector>

#include <shockbench/solver/kernels/curvilinear_integrals.hpp>
#include <shockbench/solver/kernels/radial_profile.hpp>

namespace shockbench::solver {

struct TableResolution {
  int cells_per_h = 128;  // cells per unit of u and of near v; support * cells_per_h must be whole
  int far_cells = 128;    // cells of x = s / v in [0, 1]
};

class CurvilinearTable {
 public:
  // cartesian_dim 2 (cylindrical) or 3 (spherical). Throws std::invalid_argument for another
  // dimension or a resolution that does not put every breakpoint on a node.
  CurvilinearTable(const RadialProfile& profile, int cartesian_dim,
                   TableResolution resolution = {});

  double support() const { return support_; }
  int cartesian_dim() const { return power_ + 1; }

  // K and its partials at 0 <= u <= support, v >= u (v < 0 reads as 0).
  CurvilinearValue operator()(double u, double v) const {
    const double su = u * cells_per_h_;
    const int i = su < nu_ ? static_cast<int>(su) : nu_ - 1;
    if (v <= support_) {
      const double sv = v > 0.0 ? v * cells_per_h_ : 0.0;
      const int j = sv < nu_ ? static_cast<int>(sv) : nu_ - 1;
      const CurvilinearValue p = cell(&near_[i * (nu_ + 1) + j], nu_ + 1, su - i, sv - j);
      return {p.k, p.k_u * cells_per_h_, p.k_v * cells_per_h_};
    }
    const double x = support_ / v;
    const double sx = x * far_cells_;
    const int j = sx < far_cells_ ? static_cast<int>(sx) : far_cells_ - 1;
    const CurvilinearValue b =
        cell(&far_[i * (far_cells_ + 1) + j], far_cells_ + 1, su - i, sx - j);
    // b = v^k K in the variables (u, x): undo the scaling, dx/dv = -x / v.
    const double inv_vk = power_ == 2 ? 1.0 / (v * v) : 1.0 / v;
    const double b_x = b.k_v * far_cells_;
    return {b.k * inv_vk, b.k_u * cells_per_h_ * inv_vk, -(b_x * x + power_ * b.k) * inv_vk / v};
  }

 private:
  // Value and the derivatives K_u, K_x, K_ux, each derivative times the cell sizes it is taken
  // along (so a cell is the unit square).
  struct Node {
    double f, f_u, f_x, f_ux;
  };

  // The Hermite interpolant of the cell whose lower corner is `n` ((i + 1, j) is n + stride,
  // (i, j + 1) is n + 1) at local coordinates a, b in [0, 1], and its a- and b-derivatives.
  static CurvilinearValue cell(const Node* n, int stride, double a, double b) {
    const double ha[2] = {(1.0 + 2.0 * a) * (1.0 - a) * (1.0 - a), a * a * (3.0 - 2.0 * a)};
    const double ga[2] = {a * (1.0 - a) * (1.0 - a), a * a * (a - 1.0)};
    const double dha[2] = {6.0 * a * (a - 1.0), 6.0 * a * (1.0 - a)};
    const double dga[2] = {(1.0 - a) * (1.0 - 3.0 * a), a * (3.0 * a - 2.0)};
    const double hb[2] = {(1.0 + 2.0 * b) * (1.0 - b) * (1.0 - b), b * b * (3.0 - 2.0 * b)};
    const double gb[2] = {b * (1.0 - b) * (1.0 - b), b * b * (b - 1.0)};
    const double dhb[2] = {6.0 * b * (b - 1.0), 6.0 * b * (1.0 - b)};
    const double dgb[2] = {(1.0 - b) * (1.0 - 3.0 * b), b * (3.0 * b - 2.0)};
    double p = 0.0, pa = 0.0, pb = 0.0;
    for (int m = 0; m < 2; ++m) {
      for (int l = 0; l < 2; ++l) {
        const Node& c = n[m * stride + l];
        p += ha[m] * (hb[l] * c.f + gb[l] * c.f_x) + ga[m] * (hb[l] * c.f_u + gb[l] * c.f_ux);
        pa += dha[m] * (hb[l] * c.f + gb[l] * c.f_x) + dga[m] * (hb[l] * c.f_u + gb[l] * c.f_ux);
        pb += ha[m] * (dhb[l] * c.f + dgb[l] * c.f_x) + ga[m] * (dhb[l] * c.f_u + dgb[l] * c.f_ux);
      }
    }
    return {p, pa, pb};
  }

  double support_;
  int power_;  // d - 1
  int cells_per_h_;
  int far_cells_;
  int nu_;  // cells along u (and along near v)
  std::vector<Node> near_;
  std::vector<Node> far_;
};

}  // namespace shockbench::solver
