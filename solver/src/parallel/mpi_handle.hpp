#pragma once
// mpi.h for the sources of the MPI layer, and the conversion between a Communicator's handle and
// an MPI_Comm: the public headers keep mpi.h out, so the communicator travels as an integer wide
// enough for either kind of MPI_Comm (a pointer in Open MPI, an int in MPICH).

#include <cstdint>
#include <type_traits>

// The C API only: the deprecated C++ bindings would need libmpi_cxx.
#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>

namespace shockbench::solver {

// 0 stands for MPI_COMM_WORLD.
template <typename Comm = MPI_Comm>
Comm mpi(std::uintptr_t handle) {
  if (handle == 0) return MPI_COMM_WORLD;
  if constexpr (std::is_pointer_v<Comm>) {
    return reinterpret_cast<Comm>(handle);
  } else {
    return static_cast<Comm>(handle);
  }
}

template <typename Comm = MPI_Comm>
std::uintptr_t handle_of(Comm comm) {
  if constexpr (std::is_pointer_v<Comm>) {
    return reinterpret_cast<std::uintptr_t>(comm);
  } else {
    return static_cast<std::uintptr_t>(comm);
  }
}

}  // namespace shockbench::solver
