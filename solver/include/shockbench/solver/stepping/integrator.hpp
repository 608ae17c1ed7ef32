#pragma once
// Time integrators of the particle equations (docs/method.md sec. 1.6). Both take one force
// evaluation per step and are second order for smooth flow.
//   leapfrog_kdk         kick-drift-kick leapfrog (Springel 2005; Price 2012 sec. 5.5): rates at
//                        the end of a step are evaluated with velocities and energies predicted
//                        from the previous rates, then used for the closing half-kick.
//   predictor_corrector  Monaghan's predictor-corrector (Monaghan 1989, JCP 82:1): predict to
//                        the half step with the last rates, evaluate there, then
//                        v^{n+1} = v^n + dt a^{n+1/2}, x^{n+1} = x^n + dt (v^n + v^{n+1})/2.

#include <string_view>

namespace shockbench::solver {

enum class Integrator { leapfrog_kdk, predictor_corrector };

std::string_view to_string(Integrator integrator);
// Throws std::invalid_argument listing the allowed names.
Integrator parse_integrator(std::string_view name);

}  // namespace shockbench::solver
