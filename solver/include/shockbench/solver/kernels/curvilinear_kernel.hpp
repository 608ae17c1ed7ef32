#pragma once
// 1D kernels for planar, cylindrical and spherical symmetry (docs/method.md sec. 10), as value
// types a pair loop constructs once and calls inline:
//
//   const CurvilinearKernel<CubicSpline, 3> kernel;       // spherical M4
//   const CurvilinearSample s = kernel.sample(r_i, r_j, h);  // s.w, s.dw_dri, s.dw_drj, s.dw_dh
//
// CurvilinearKernel<Def, Dim> integrates the Dim-dimensional Cartesian kernel over the symmetry
// directions: Dim = 1 planar (the 1D kernel of W(r_i - r_j)), 2 cylindrical (masses per radian
// per unit length, integral of W(r', r, h) r' dr' = 1), 3 spherical (masses per steradian,
// integral of W r'^2 dr' = 1). The spherical M4 is the closed form of spherical_cubic_spline.hpp;
// every other curvilinear kernel reads a table (curvilinear_table.hpp) built on first use, once
// per kernel and geometry, thread-safely (a function-local static), and then only read. Radii
// are >= 0; no call allocates or dispatches virtually.

#include <shockbench/solver/kernels/curvilinear_sample.hpp>
#include <shockbench/solver/kernels/curvilinear_table.hpp>
#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/solver/kernels/radial_profile.hpp>
#include <shockbench/solver/kernels/spherical_cubic_spline.hpp>

namespace shockbench::solver {

// The table of Kernel<Def, Dim> in its geometry, built on first call (thread-safe).
template <typename Def, int Dim>
const CurvilinearTable& curvilinear_table() {
  static const CurvilinearTable table(radial_profile<Kernel<Def, Dim>>(), Dim);
  return table;
}

template <typename Def, int Dim>
class TabulatedCurvilinearKernel {
  static_assert(Dim == 2 || Dim == 3, "TabulatedCurvilinearKernel: Dim must be 2 or 3");

 public:
  using Definition = Def;
  static constexpr int cartesian_dim = Dim;
  static constexpr double support = Def::support;
  static constexpr double sigma = Kernel<Def, Dim>::sigma;

  TabulatedCurvilinearKernel() : table_(&curvilinear_table<Def, Dim>()) {}

  CurvilinearSample sample(double ri, double rj, double h) const {
    const double h_inv = 1.0 / h;
    const double u = (ri > rj ? ri - rj : rj - ri) * h_inv;
    if (u >= support) return {};
    return scale_curvilinear<Dim>(sigma, ri, rj, h_inv, (*table_)(u, (ri + rj) * h_inv));
  }
  double W(double ri, double rj, double h) const { return sample(ri, rj, h).w; }

 private:
  const CurvilinearTable* table_;
};

// Planar: the 1D kernel of the separation.
template <typename Def>
class PlanarKernel {
 public:
  using Definition = Def;
  static constexpr int cartesian_dim = 1;
  static constexpr double support = Def::support;

  constexpr CurvilinearSample sample(double ri, double rj, double h) const {
    using K = Kernel<Def, 1>;
    const double sign = ri > rj ? 1.0 : (ri < rj ? -1.0 : 0.0);
    const double r = (ri - rj) * sign;
    const double dwdr = K::dWdr(r, h) * sign;
    return {K::W(r, h), dwdr, -dwdr, K::dWdh(r, h)};
  }
  constexpr double W(double ri, double rj, double h) const { return sample(ri, rj, h).w; }
};

namespace detail {
template <typename Def, int Dim>
struct CurvilinearChoice {
  using type = TabulatedCurvilinearKernel<Def, Dim>;
};
template <typename Def>
struct CurvilinearChoice<Def, 1> {
  using type = PlanarKernel<Def>;
};
template <>
struct CurvilinearChoice<CubicSpline, 3> {
  using type = SphericalCubicSplineKernel;
};
}  // namespace detail

template <typename Def, int Dim>
using CurvilinearKernel = typename detail::CurvilinearChoice<Def, Dim>::type;

}  // namespace shockbench::solver
