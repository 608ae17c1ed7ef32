#include <stdexcept>
#include <string>

#include <shockbench/solver/kernels/kernel_type.hpp>

namespace shockbench::solver {

KernelType parse_kernel(std::string_view name) {
  for (const KernelType type : all_kernel_types) {
    if (name == to_string(type)) return type;
  }
  std::string allowed;
  for (const KernelType type : all_kernel_types) {
    if (!allowed.empty()) allowed += ", ";
    allowed += to_string(type);
  }
  throw std::invalid_argument("kernel '" + std::string(name) + "' is unknown (allowed: " + allowed
                              + ")");
}

std::string_view to_string(KernelType type) {
  return with_kernel<1>(type, []<typename K>() { return K::Definition::name; });
}

double support_of(KernelType type) {
  return with_kernel<1>(type, []<typename K>() { return K::support; });
}

double default_eta_of(KernelType type) {
  return with_kernel<1>(type, []<typename K>() { return K::Definition::default_eta; });
}

}  // namespace shockbench::solver
