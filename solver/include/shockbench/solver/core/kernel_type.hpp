#pragma once
// Run-time choice of kernel, and the dispatch that turns it into a compile-time Kernel<Def, Dim>
// so the pair loops are instantiated per kernel and dimension and the choice costs nothing in
// them.

#include <array>
#include <stdexcept>
#include <string_view>

#include <shockbench/solver/kernels/kernel.hpp>

namespace shockbench::solver {

enum class KernelType { cubic, quartic, quintic, wendland_c2, wendland_c4, wendland_c6 };

inline constexpr std::array<KernelType, 6> all_kernel_types{
    KernelType::cubic,       KernelType::quartic,     KernelType::quintic,
    KernelType::wendland_c2, KernelType::wendland_c4, KernelType::wendland_c6};

// Accepts the names cubic, quartic, quintic, wendland-c2, wendland-c4, wendland-c6; throws
// std::invalid_argument naming the allowed kernel names.
KernelType parse_kernel(std::string_view name);
std::string_view to_string(KernelType type);
double support_of(KernelType type);      // support radius in units of h
double default_eta_of(KernelType type);  // default h / (m/rho)^(1/d)

// Calls f.template operator()<Kernel<Def, Dim>>() for the chosen kernel; every instantiation
// must return the same type.
template <int Dim, typename F>
decltype(auto) with_kernel(KernelType type, F&& f) {
  switch (type) {
    case KernelType::cubic:
      return f.template operator()<Kernel<CubicSpline, Dim>>();
    case KernelType::quartic:
      return f.template operator()<Kernel<QuarticSpline, Dim>>();
    case KernelType::quintic:
      return f.template operator()<Kernel<QuinticSpline, Dim>>();
    case KernelType::wendland_c2:
      return f.template operator()<Kernel<WendlandC2, Dim>>();
    case KernelType::wendland_c4:
      return f.template operator()<Kernel<WendlandC4, Dim>>();
    case KernelType::wendland_c6:
      return f.template operator()<Kernel<WendlandC6, Dim>>();
  }
  throw std::invalid_argument("with_kernel: type is not a KernelType enumerator");
}

}  // namespace shockbench::solver
