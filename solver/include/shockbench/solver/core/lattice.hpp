#pragma once
// Regular particle lattices filling an axis-aligned region [lo, hi].
//
// Every lattice is built on a rectangular grid of rows[k] planes per axis k, with plane spacing
// d_k = (hi_k - lo_k) / rows[k] and the first plane d_k / 2 from the lower face. A particle sits
// at each grid point lo + (i + 1/2) d (the cell centres), so
//   - a face of the region lies halfway between two planes: a mirror wall there puts the mirror
//     images of a cubic lattice exactly on the lattice's continuation (docs/method.md sec. 3.2),
//     and
//   - copies of the region tile space seamlessly (periodic wrap), given the parity rule below.
//
// Types:
//   cubic         simple cubic (square in 2D): every grid point.
//   close_packed  1D: as cubic. 2D: hexagonal (triangular) lattice; 3D: face-centred cubic. Both
//                 are the grid points with i_0 + ... + i_{d-1} even, on a grid with
//                 2D  d = (a/2, a sqrt(3)/2)   (a: nearest-neighbour distance),
//                 3D  d = (a/sqrt(2)) (1, 1, 1),
//                 so every row count must be even for the parity pattern to repeat across a
//                 periodic face. Mirror images across a face do not continue a close-packed
//                 lattice (its mirror planes pass through rows, not between them).
//   body_centred  1D: as cubic. 2D: the square lattice turned by 45 degrees; 3D: body-centred
//                 cubic. Both are the grid points whose indices all have the same parity, on a
//                 grid with equal spacing d per axis (every row count even, as above). Its
//                 planes normal to an axis are close together (d apart), so the lattice stays
//                 resolved by the kernel when a planar wave stretches it along that axis, where
//                 a cubic lattice's planes part by the full stretch (docs/method.md, "Lattices
//                 under planar expansion").
//
// "spacing" Delta always means the mean spacing, (volume per particle)^(1/d), so a given
// resolution 1/Delta has the same number density on either lattice type:
//   2D close-packed a = Delta (2/sqrt 3)^(1/2);  3D close-packed a = Delta 2^(1/6);
//   body-centred d = Delta 2^(-(d-1)/d).
// Counts are rounded, so the actual plane spacing per axis is (hi - lo) / rows, reported in
// LatticeGeometry::row_spacing; the volume per particle is exact: box volume / count.
//
// Order of positions: axis 0 fastest, then axis 1, then axis 2 (deterministic).

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

enum class LatticeType { cubic, close_packed, body_centred };

// Throws std::invalid_argument naming the allowed names ("cubic", "close_packed",
// "body_centred").
LatticeType parse_lattice(std::string_view name);
std::string_view to_string(LatticeType type);

template <int Dim>
struct LatticeGeometry {
  LatticeType type = LatticeType::cubic;
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Zero();
  std::array<std::size_t, Dim> rows{};        // grid planes per axis
  Vec<Dim> row_spacing = Vec<Dim>::Zero();    // (hi - lo) / rows, per axis
  std::size_t count = 0;                      // particles
  double cell_volume = 0.0;                   // volume per particle = box volume / count
  double mean_spacing() const;                // cell_volume^(1/Dim)
  double nearest_neighbour_distance() const;  // smallest particle separation
};

template <int Dim>
struct Lattice {
  LatticeGeometry<Dim> geometry;
  std::vector<Vec<Dim>> positions;
};

// True if the lattice keeps only some grid points by a parity rule (close-packed and
// body-centred, Dim >= 2); such lattices need even row counts.
constexpr bool uses_parity(LatticeType type, int dim) {
  return type != LatticeType::cubic && dim >= 2;
}

// Grid points per particle: 1 (cubic), 2 (close-packed), 2^(dim-1) (body-centred).
constexpr std::size_t grid_points_per_particle(LatticeType type, int dim) {
  if (!uses_parity(type, dim)) return 1;
  return type == LatticeType::close_packed ? 2 : std::size_t{1} << (dim - 1);
}

// True if the grid point with indices i belongs to the lattice: close-packed keeps an even
// index sum, body-centred indices that all share the parity of the first.
template <int Dim>
constexpr bool keeps_grid_point(LatticeType type, const std::array<std::size_t, Dim>& i) {
  if (!uses_parity(type, Dim)) return true;
  if (type == LatticeType::close_packed) {
    std::size_t sum = 0;
    for (std::size_t v : i) sum += v;
    return sum % 2 == 0;
  }
  for (std::size_t v : i) {
    if (v % 2 != i[0] % 2) return false;
  }
  return true;
}

// Grid-plane spacing per axis of the ideal lattice whose volume per particle is spacing^Dim.
template <int Dim>
Vec<Dim> nominal_row_spacing(LatticeType type, double spacing);

// Number of planes for a length at a nominal plane spacing: round(length / row_spacing), at
// least 1; for a parity lattice the nearest even number, at least 2.
std::size_t rows_for(LatticeType type, int dim, double length, double row_spacing);

// Fills [lo, hi] at mean spacing `spacing` (> 0); rows per axis from rows_for.
template <int Dim>
Lattice<Dim> make_lattice(LatticeType type, const Vec<Dim>& lo, const Vec<Dim>& hi, double spacing);

// Fills [lo, hi] with exactly `rows` planes per axis (each >= 1; even for a parity lattice).
template <int Dim>
Lattice<Dim> make_lattice_with_rows(LatticeType type, const Vec<Dim>& lo, const Vec<Dim>& hi,
                                    const std::array<std::size_t, Dim>& rows);

}  // namespace shockbench::solver
