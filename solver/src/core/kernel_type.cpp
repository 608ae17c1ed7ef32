#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"

#include <shockbench/solver/core/kernel_type.hpp>

namespace shockbench::solver {

namespace {

// The names come from the kernel definitions (K::Definition::name).
const EnumNames<KernelType, all_kernel_types.size()>& kernel_names() {
  static const auto names = [] {
    EnumNames<KernelType, all_kernel_types.size()> table{};
    for (std::size_t k = 0; k < all_kernel_types.size(); ++k) {
      table[k] = {all_kernel_types[k], to_string(all_kernel_types[k])};
    }
    return table;
  }();
  return names;
}

}  // namespace

KernelType parse_kernel(std::string_view name) {
  return parse_enum("kernel", name, kernel_names());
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
