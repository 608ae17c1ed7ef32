#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"

#include <shockbench/solver/boundaries/box_faces.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<FaceKind, 3> face_kind_names{{
    {FaceKind::periodic, "periodic"},
    {FaceKind::wall, "wall"},
    {FaceKind::open, "open"},
}};
}  // namespace

FaceKind parse_face_kind(std::string_view name) {
  return parse_enum("face kind", name, face_kind_names);
}

std::string_view to_string(FaceKind kind) {
  return enum_name(kind, face_kind_names);
}

template <int Dim>
bool BoxFaces<Dim>::has_walls() const {
  for (int k = 0; k < Dim; ++k) {
    if (is_wall(k, 0) || is_wall(k, 1)) return true;
  }
  return false;
}

template <int Dim>
void BoxFaces<Dim>::validate() const {
  for (int k = 0; k < Dim; ++k) {
    const std::string axis = "axis " + std::to_string(k);
    if (!(box.hi[k] > box.lo[k])) {
      throw std::invalid_argument("BoxFaces.box: hi must exceed lo on " + axis);
    }
    const bool lo_periodic = faces[k][0] == FaceKind::periodic;
    const bool hi_periodic = faces[k][1] == FaceKind::periodic;
    if (lo_periodic != hi_periodic) {
      throw std::invalid_argument("BoxFaces.faces: " + axis
                                  + " must be periodic at both faces or at neither");
    }
    if (box.periodic[k] != lo_periodic) {
      throw std::invalid_argument("BoxFaces.box.periodic disagrees with BoxFaces.faces on " + axis);
    }
  }
}

template <int Dim>
BoxFaces<Dim> BoxFaces<Dim>::with_axes(const Vec<Dim>& lo, const Vec<Dim>& hi,
                                       const std::array<FaceKind, Dim>& per_axis) {
  BoxFaces spec;
  spec.box.lo = lo;
  spec.box.hi = hi;
  for (int k = 0; k < Dim; ++k) {
    spec.faces[k] = {per_axis[k], per_axis[k]};
    spec.box.periodic[k] = per_axis[k] == FaceKind::periodic;
  }
  spec.validate();
  return spec;
}

template struct BoxFaces<1>;
template struct BoxFaces<2>;
template struct BoxFaces<3>;

}  // namespace shockbench::solver
