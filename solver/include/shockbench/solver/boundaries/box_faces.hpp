#pragma once
// What happens at each face of the computational box: periodic, a reflecting (slip) wall, or
// open (nothing: particles may leave, and no ghosts complete their kernel sums).

#include <array>
#include <string_view>

#include <shockbench/solver/core/box.hpp>

namespace shockbench::solver {

enum class FaceKind { periodic, wall, open };

// Throws std::invalid_argument naming the allowed names ("periodic", "wall", "open").
FaceKind parse_face_kind(std::string_view name);
std::string_view to_string(FaceKind kind);

template <int Dim>
struct BoxFaces {
  // Face positions: box.lo[k] and box.hi[k]. box.periodic[k] must be true exactly when both
  // faces of axis k are periodic.
  Box<Dim> box;
  // faces[k][0]: the face x_k = box.lo[k]; faces[k][1]: the face x_k = box.hi[k].
  std::array<std::array<FaceKind, 2>, Dim> faces{};

  bool is_wall(int axis, int side) const { return faces[axis][side] == FaceKind::wall; }
  bool has_walls() const;
  // True if x lies beyond one of the wall faces (a particle there must be reflected first).
  bool beyond_a_wall(const Vec<Dim>& x) const {
    for (int k = 0; k < Dim; ++k) {
      if (is_wall(k, 0) && x[k] < box.lo[k]) return true;
      if (is_wall(k, 1) && x[k] > box.hi[k]) return true;
    }
    return false;
  }

  // Throws std::invalid_argument if lo >= hi on an axis, if exactly one face of an axis is
  // periodic, or if box.periodic disagrees with the faces.
  void validate() const;

  // Both faces of axis k of kind per_axis[k]; box.periodic set to match.
  static BoxFaces with_axes(const Vec<Dim>& lo, const Vec<Dim>& hi,
                            const std::array<FaceKind, Dim>& per_axis);
};

}  // namespace shockbench::solver
