#include <stdexcept>
#include <string>

#include <shockbench/solver/stepping/integrator.hpp>

namespace shockbench::solver {

std::string_view to_string(Integrator integrator) {
  return integrator == Integrator::leapfrog_kdk ? "leapfrog_kdk" : "predictor_corrector";
}

Integrator parse_integrator(std::string_view name) {
  if (name == "leapfrog_kdk") return Integrator::leapfrog_kdk;
  if (name == "predictor_corrector") return Integrator::predictor_corrector;
  throw std::invalid_argument("integrator '" + std::string(name)
                              + "' is unknown (allowed: leapfrog_kdk, predictor_corrector)");
}

}  // namespace shockbench::solver
