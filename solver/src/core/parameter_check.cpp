#include <sstream>
#include <stdexcept>

#include <shockbench/solver/core/parameter_check.hpp>

namespace shockbench::solver {

void require_parameter(bool ok, std::string_view name, std::string_view rule, double value) {
  if (ok) return;
  std::ostringstream message;
  message.precision(17);
  message << name << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(message.str());
}

}  // namespace shockbench::solver
