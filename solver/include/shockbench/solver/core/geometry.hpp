#pragma once
// The symmetry of a one-dimensional run (docs/method.md sec. 10): particles are planar slabs,
// coaxial cylinders (masses per radian per unit length) or concentric spherical shells (masses
// per steradian). The value is the dimension of the Cartesian kernel that the run's 1D kernel
// integrates over the symmetry directions, as for reference::Geometry (Kamm & Timmes' j).

#include <array>
#include <string_view>

namespace shockbench::solver {

enum class Geometry { planar = 1, cylindrical = 2, spherical = 3 };

inline constexpr std::array<Geometry, 3> all_geometries{Geometry::planar, Geometry::cylindrical,
                                                        Geometry::spherical};

// Accepts "planar", "cylindrical", "spherical"; throws std::invalid_argument naming them.
Geometry parse_geometry(std::string_view name);
std::string_view to_string(Geometry geometry);

// 1 planar, 2 cylindrical, 3 spherical.
constexpr int cartesian_dimension(Geometry geometry) {
  return static_cast<int>(geometry);
}

}  // namespace shockbench::solver
