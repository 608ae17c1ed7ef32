#pragma once
// What the supersonic flow problems past solid bodies (docs/method.md sec. 4.1, 4.2) share: the
// oblique wedge (wedge.cpp) and the Mach 3 wind tunnel with a forward-facing step
// (windtunnel_step.cpp). Both are 2D, start from a cubic lattice at the inflow state with the
// bodies cut out, and have a supersonic inflow buffer on the left face and an outflow on the
// right. They have no exact solution to sample at the particles; their metrics (wedge_metrics.hpp,
// windtunnel_metrics.hpp) compare what has one number (a shock angle, a plateau, a pitot
// pressure) with reference/, and a density grid goes beside them for self-convergence.
//
// Keys both read (overridable with --set):
//   InitialConditions: gamma, rho (1.4), p (1): the inflow and initial state; speed = mach * c.
//   Case: mach (3), length, height (1): the measured domain [0, length] x [0, height];
//         margin_rows (5): outflow margin in lattice rows; departure_mach (0.1): exits.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <shockbench/solver/boundaries/body.hpp>
#include <shockbench/solver/boundaries/boundary_spec.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/setups/initial_conditions.hpp>
#include <shockbench/solver/stepping/simulation.hpp>
#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

struct CaseSettings;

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

// The inflow state and the measured domain (throws ParameterError naming file, key and range).
FlowGeometry read_flow_domain(ParameterSet& p, const CaseSettings& s, const std::string& problem,
                              double default_length);

// The lattice spacing, the initial smoothing length, the outflow margin (at least the kernel's
// reach) and the exits' departure Mach number; after read_flow_domain and the bodies' keys.
void read_flow_margin(ParameterSet& p, const CaseSettings& s, FlowGeometry& g);

// An upper estimate of the particle count: at most a few units of length on a side.
double flow_particle_estimate(const CaseSettings& s);

// The cubic lattice at the inflow state over the domain and the outflow margins, [0, length +
// margin] x [0, top], with the bodies cut out; its box's faces are open, but for the top face
// (`top_face`).
solver::InitialConditions<2> flow_initial_state(const FlowGeometry& g, const solver::Scheme& scheme,
                                                double top, solver::FaceKind top_face);

// The box's faces of `initial`, the inflow buffer on the left face, the exit on the right and
// the bodies.
solver::BoundarySpec<2> flow_boundaries(const FlowGeometry& g, const CaseSettings& s,
                                        const solver::InitialConditions<2>& initial);

// An exit on the upper face of `axis` at `face`.
solver::OutflowSpec<2> flow_exit(const FlowGeometry& g, int axis, double face);

// Throws ParameterError naming the problem if the boundaries are inconsistent.
void validate_flow_boundaries(const solver::BoundarySpec<2>& b, const FlowGeometry& g);

// density_grid.csv of the final particles: 100 cells per unit length over the measured domain.
void write_flow_density_grid(const std::filesystem::path& folder, const FlowGeometry& g,
                             const solver::ParticleSet<2>& particles, std::size_t n_real);

}  // namespace shockbench::verification
