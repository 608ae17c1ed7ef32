#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/boundary_spec.hpp>

namespace shockbench::solver {

template <int Dim>
void BoundarySpec<Dim>::validate() const {
  box_faces.validate();
  auto require_open = [&](int axis, int side, const std::string& what) {
    if (axis < 0 || axis >= Dim || (side != 0 && side != 1)) {
      throw std::invalid_argument(what + ": axis must be 0 .. Dim - 1 and side 0 or 1");
    }
    if (box_faces.faces[axis][side] != FaceKind::open) {
      throw std::invalid_argument(what + ": the face (axis " + std::to_string(axis) + ", side "
                                  + std::to_string(side) + ") must be open in box_faces, not "
                                  + std::string(to_string(box_faces.faces[axis][side])));
    }
  };
  if (inflow) require_open(inflow->axis, inflow->side, "BoundarySpec.inflow");
  for (const auto& o : outflows) require_open(o.axis, o.side, "BoundarySpec.outflows");
  if (Dim != 2 && !bodies.empty()) {
    throw std::invalid_argument("BoundarySpec.bodies: polygon bodies exist in 2D only");
  }
  for (const auto& b : bodies) b.validate();
  if (corner_fix.options.enabled) {
    if (corner_fix.corners.empty()) {
      throw std::invalid_argument("BoundarySpec.corner_fix: enabled without corners");
    }
    if (!(corner_fix.reference_entropy > 0.0 && std::isfinite(corner_fix.reference_entropy))) {
      throw std::invalid_argument(
          "BoundarySpec.corner_fix.reference_entropy must be finite and > 0");
    }
    if (!(corner_fix.options.radius > 0.0 && std::isfinite(corner_fix.options.radius))) {
      throw std::invalid_argument("BoundarySpec.corner_fix.options.radius must be finite and > 0");
    }
  }
}

template struct BoundarySpec<1>;
template struct BoundarySpec<2>;
template struct BoundarySpec<3>;

}  // namespace shockbench::solver
