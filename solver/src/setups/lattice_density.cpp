#include <array>
#include <cmath>
#include <limits>

#include <shockbench/solver/setups/lattice_density.hpp>

namespace shockbench::solver {
namespace {

// V sum_j W(|x_j - x_c|, h) over a unit-spacing lattice around its most central particle.
template <int Dim>
double summation(const Lattice<Dim>& lattice, KernelType kernel, double h) {
  const auto& x = lattice.positions;
  std::size_t centre = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].norm() < best) best = x[i].norm(), centre = i;
  }
  const double volume = lattice.geometry.cell_volume;
  return with_kernel<Dim>(kernel, [&]<typename K>() {
    double sum = 0.0;
    for (const auto& p : x) sum += K::W((p - x[centre]).norm(), h);
    return volume * sum;
  });
}

}  // namespace

template <int Dim>
double lattice_summation_factor(KernelType kernel, LatticeType type, double eta, bool adaptive) {
  // Whole rows at the nominal spacing, so the lattice's mean spacing is exactly 1 (rounded row
  // counts over a fixed length would change h / spacing, and with it the factor).
  const double reach = support_of(kernel) * eta + 3.0;
  const Vec<Dim> d = nominal_row_spacing<Dim>(type, 1.0);
  std::array<std::size_t, Dim> rows{};
  for (int k = 0; k < Dim; ++k) rows[k] = rows_for(type, Dim, 2.0 * reach, d[k]);
  Vec<Dim> hi;
  for (int k = 0; k < Dim; ++k) hi[k] = 0.5 * static_cast<double>(rows[k]) * d[k];
  const Lattice<Dim> lattice = make_lattice_with_rows<Dim>(type, -hi, hi, rows);
  double s = summation(lattice, kernel, eta);
  if (adaptive) {
    for (int k = 0; k < 50; ++k) {  // a contraction: S changes h by S^(-1/d) ~ 1e-3
      const double next = summation(lattice, kernel, eta / std::pow(s, 1.0 / Dim));
      if (std::abs(next - s) < 1e-15) break;
      s = next;
    }
  }
  return s;
}

template double lattice_summation_factor<1>(KernelType, LatticeType, double, bool);
template double lattice_summation_factor<2>(KernelType, LatticeType, double, bool);
template double lattice_summation_factor<3>(KernelType, LatticeType, double, bool);

}  // namespace shockbench::solver
