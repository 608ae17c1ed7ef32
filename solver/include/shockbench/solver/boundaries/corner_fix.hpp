#pragma once
// The Woodward & Colella (1984) corner treatment for the Mach 3 step (docs/method.md sec. 4.1), as
// a switch that is off by default: for the particles within `radius` smoothing lengths of a convex
// corner (the step's top corner, the centre of a rarefaction fan), reset the entropy function A = p
// / rho^gamma to that of a reference (upstream) state and rescale the speed so that the total
// enthalpy per unit mass
//   H = |v|^2 / 2 + gamma / (gamma - 1) p / rho
// is unchanged (the direction of v is kept). W&C apply it in the few zones next to the corner to
// stop the spurious entropy layer along the step top; docs/method.md sec. 4.1: the rule as usually
// reported, and whether Omang et al. used it is unknown, hence the switch.
//
// Two ways to reach the reference entropy (mode):
//   density          W&C's finite-volume form: p kept, rho = (p / A_ref)^(1 / gamma), and u and
//                    cs from p and the new rho. With summation density the next density loop
//                    recomputes rho from the particle positions, so what persists is the new u.
//   internal_energy  the summation-density form: rho kept, p = A_ref rho^gamma, u and cs from it,
//                    so the entropy is still A_ref after the next density loop (positions
//                    unchanged). Recommended for SPH; density is the literal rule.
// Either way the reset particles' p, rho, u, cs and v change; mass and positions do not, so the
// fix does not conserve energy or momentum (it is a local repair, like W&C's).
//
// Call point: once per step after the density loop and the equation of state, before the ghosts
// take their parents' fields and before the force loop, for real particles only:
//   if (fix.enabled) apply_corner_fix(particles, n_real, corner, A_ref, gamma, fix);
// with A_ref = entropy_function(p_inflow, rho_inflow, gamma).

#include <cstddef>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

enum class CornerFixMode { density, internal_energy };

struct CornerFixOptions {
  bool enabled = false;  // off by default: results are reported with and without it
  double radius = 1.5;   // particles with |x - corner| < radius * h_i are reset, > 0 (1-2 h)
  CornerFixMode mode = CornerFixMode::density;
};

struct CornerFixReport {
  std::size_t reset = 0;    // particles whose entropy was reset
  std::size_t clamped = 0;  // of those, particles whose enthalpy could not be kept (v set to 0:
                            // the reference entropy needs more enthalpy than they have, or
                            // they were at rest with kinetic energy to give)
};

// A = p / rho^gamma.
double entropy_function(double p, double rho, double gamma);

// Applies the reset to real particles [0, n_real) within options.radius * h_i of `corner`, if
// options.enabled (otherwise returns {} and touches nothing). Particles with p <= 0 or rho <= 0
// are left alone. Throws std::invalid_argument if reference_entropy is not finite and > 0,
// gamma is not finite and > 1, or radius is not finite and > 0.
template <int Dim>
CornerFixReport apply_corner_fix(ParticleSet<Dim>& particles, std::size_t n_real,
                                 const Vec<Dim>& corner, double reference_entropy, double gamma,
                                 const CornerFixOptions& options);

}  // namespace shockbench::solver
