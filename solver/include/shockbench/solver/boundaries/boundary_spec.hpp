#pragma once
// Everything a Simulation needs to know about its boundaries: the box faces (periodic, wall or
// open, box_faces.hpp), and on open faces a supersonic inflow (inflow.hpp) or outflow
// (outflow.hpp); solid bodies as polygons (body.hpp, 2D only) with slip walls by mirror ghosts;
// and the Woodward-Colella corner switch (corner_fix.hpp) at given convex corners.
//
// A BoxFaces converts to a BoundarySpec with no inflow, outflow or body: such a run takes the
// same code path, and gives the same results, as before open boundaries existed.
//
// The face of the inflow and of each outflow must be `open` in `box_faces` (an open face without
// either lets particles leave unnoticed: the conservation balance then shows it). A face that a
// body replaces (the floor of the wind tunnel) is open too.

#include <optional>
#include <vector>

#include <shockbench/solver/boundaries/body.hpp>
#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/boundaries/corner_fix.hpp>
#include <shockbench/solver/boundaries/inflow.hpp>
#include <shockbench/solver/boundaries/outflow.hpp>

namespace shockbench::solver {

template <int Dim>
struct CornerSwitch {
  CornerFixOptions options;        // options.enabled: the switch (off by default)
  std::vector<Vec<Dim>> corners;   // convex corners the fix acts at (the step's top corner)
  double reference_entropy = 0.0;  // A_ref = p / rho^gamma of the upstream state, > 0 if on
};

template <int Dim>
struct BoundarySpec {
  BoxFaces<Dim> box_faces;
  std::optional<InflowSpec<Dim>> inflow;  // at most one inflow face
  std::vector<OutflowSpec<Dim>> outflows;
  std::vector<Body> bodies;  // 2D only
  CornerSwitch<Dim> corner_fix;

  BoundarySpec() = default;
  BoundarySpec(BoxFaces<Dim> faces) : box_faces(std::move(faces)) {}  // NOLINT: implicit

  // Particles enter or leave: the particle count changes and the balance counts fluxes.
  bool open() const { return inflow.has_value() || !outflows.empty(); }
  // Anything beyond the box faces (then the boundary blocks of inflow.hpp are made).
  bool extended() const { return open() || !bodies.empty(); }

  // Throws std::invalid_argument naming the problem: box_faces invalid, an inflow or outflow face
  // that is not open, bodies in a dimension other than 2, an invalid body, or the corner switch
  // on without corners or with a reference entropy that is not finite and > 0.
  void validate() const;
};

}  // namespace shockbench::solver
