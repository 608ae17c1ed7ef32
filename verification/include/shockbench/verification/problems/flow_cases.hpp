#pragma once
// The supersonic flow cases past solid bodies (docs/method.md sec. 4.1, 4.2): the oblique wedge
// (problem `wedge`) and the Mach 3 wind tunnel with a forward-facing step (`windtunnel_step`).
// Both are 2D, start from a cubic lattice at the inflow state with the bodies cut out, and have a
// supersonic inflow buffer on the left face and an outflow on the right (the wedge also at the
// top). They have no exact solution to sample at the particles; their metrics (wedge_metrics.hpp,
// windtunnel_metrics.hpp) compare what has one number (a shock angle, a plateau, a pitot
// pressure) with reference/.
//
// Case keys (section Case, overridable with --set):
//   wedge:            mach (3), theta_deg (20), x_ramp (0.25), length (2), height (1)
//   windtunnel_step:  mach (3), step_x (0.6), step_height (0.2), length (3), height (1),
//                     corner_fix (false), corner_fix_mode (density | internal_energy),
//                     corner_fix_radius (1.5, in smoothing lengths), corner_fix_entropy
//                     (normal_shock: the entropy behind the normal shock, that of the gas arriving
//                     at the corner; inflow: the free stream's)
//   both:             margin_rows (5): outflow margin in lattice rows
// InitialConditions: gamma, rho, p (the inflow and initial state; speed = mach * c).

#include <optional>
#include <string>
#include <vector>

#include <shockbench/solver/boundaries/body.hpp>
#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

struct FlowGeometry {
  std::string problem;  // wedge or windtunnel_step
  double gamma = 1.4;
  double rho1 = 1.4, p1 = 1.0;  // inflow state
  double mach = 3.0;
  double length = 2.0, height = 1.0;  // the measured domain [0, length] x [0, height]
  double spacing = 0.02;              // lattice spacing 1 / resolution
  double h0 = 0.024;                  // initial smoothing length
  double margin = 0.1;                // outflow margin beyond each exit face
  // Exits (outflow.hpp): departures at normal Mach >= departure_mach (< 0: copies only), and
  // for the wedge the exact far-field pressure for subsonic departures.
  double departure_mach = 0.1;
  bool exit_pressure_exact = false;
  // wedge
  double theta_deg = 20.0, x_ramp = 0.25;
  // windtunnel_step
  double step_x = 0.6, step_height = 0.2;
  bool corner_fix = false;
  std::vector<solver::Body> bodies;
};

bool is_flow_problem(const std::string& problem);

struct FlowSetup {
  solver::InitialConditions<2> initial;
  solver::BoundarySpec<2> boundary;
  FlowGeometry geometry;
};

// Reads the keys above (throws ParameterError naming file, key and range).
FlowSetup flow_setup(ParameterSet& p, const solver::Scheme& scheme,
                     const solver::SimulationOptions& options, double resolution,
                     const std::string& problem);

}  // namespace shockbench::verification
