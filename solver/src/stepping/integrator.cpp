#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"

#include <shockbench/solver/stepping/integrator.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<Integrator, 2> integrator_names{{
    {Integrator::leapfrog_kdk, "leapfrog_kdk"},
    {Integrator::predictor_corrector, "predictor_corrector"},
}};
}  // namespace

std::string_view to_string(Integrator integrator) {
  return enum_name(integrator, integrator_names);
}

Integrator parse_integrator(std::string_view name) {
  return parse_enum("integrator", name, integrator_names);
}

}  // namespace shockbench::solver
