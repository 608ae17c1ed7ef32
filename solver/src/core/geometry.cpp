#include "core/enum_names.hpp"

#include <shockbench/solver/core/geometry.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<Geometry, 3> geometry_names{{
    {Geometry::planar, "planar"},
    {Geometry::cylindrical, "cylindrical"},
    {Geometry::spherical, "spherical"},
}};
}  // namespace

Geometry parse_geometry(std::string_view name) {
  return parse_enum("geometry", name, geometry_names);
}

std::string_view to_string(Geometry geometry) {
  return enum_name(geometry, geometry_names);
}

}  // namespace shockbench::solver
