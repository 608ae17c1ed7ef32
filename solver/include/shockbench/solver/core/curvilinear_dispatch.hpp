#pragma once
// Run-time choice of geometry and kernel turned into a compile-time 1D curvilinear kernel
// (kernels/curvilinear_kernel.hpp), as with_kernel does for the Cartesian kernels, so a radial
// pair loop is instantiated per kernel and geometry.

#include <stdexcept>

#include <shockbench/solver/core/geometry.hpp>
#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/kernels/curvilinear_kernel.hpp>

namespace shockbench::solver {

// Calls f.template operator()<CurvilinearKernel<Def, cartesian_dimension(geometry)>>() for the
// chosen kernel; every instantiation must return the same type.
template <typename F>
decltype(auto) with_curvilinear_kernel(Geometry geometry, KernelType type, F&& f) {
  const auto in = [&]<int Dim>() -> decltype(auto) {
    return with_kernel<Dim>(type, [&]<typename K>() -> decltype(auto) {
      return f.template operator()<CurvilinearKernel<typename K::Definition, Dim>>();
    });
  };
  switch (geometry) {
    case Geometry::planar:
      return in.template operator()<1>();
    case Geometry::cylindrical:
      return in.template operator()<2>();
    case Geometry::spherical:
      return in.template operator()<3>();
  }
  throw std::invalid_argument("with_curvilinear_kernel: geometry is not a Geometry enumerator");
}

}  // namespace shockbench::solver
