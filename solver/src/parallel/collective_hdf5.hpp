#pragma once
// Property lists for an HDF5 file that the ranks of a communicator write together through
// MPI-IO (parallel HDF5). The caller owns the lists it gets (H5Pclose).

#include <hdf5.h>

#include <shockbench/solver/parallel/communicator.hpp>

namespace shockbench::solver {

// Whether this build has parallel HDF5 (an MPI build linked against HDF5's MPI flavour).
bool collective_hdf5_available();
// File access over MPI-IO on comm's ranks. Throws std::logic_error without parallel HDF5.
hid_t collective_file_access(const Communicator& comm);
// Transfers in which every rank takes part (collective MPI-IO), for the particle datasets.
hid_t collective_transfer();

}  // namespace shockbench::solver
