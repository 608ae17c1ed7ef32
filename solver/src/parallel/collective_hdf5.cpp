#include "parallel/collective_hdf5.hpp"

#include <stdexcept>

#if SHOCKBENCH_HAVE_MPI && defined(H5_HAVE_PARALLEL)
#define SHOCKBENCH_COLLECTIVE_HDF5 1
#include "parallel/mpi_handle.hpp"
#else
#define SHOCKBENCH_COLLECTIVE_HDF5 0
#endif

namespace shockbench::solver {
namespace {

hid_t checked(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
  return id;
}

}  // namespace

bool collective_hdf5_available() {
  return SHOCKBENCH_COLLECTIVE_HDF5 != 0;
}

hid_t collective_file_access([[maybe_unused]] const Communicator& comm) {
#if SHOCKBENCH_COLLECTIVE_HDF5
  const hid_t fapl = checked(H5Pcreate(H5P_FILE_ACCESS), "creating file access properties");
  if (H5Pset_fapl_mpio(fapl, mpi(comm.native_handle()), MPI_INFO_NULL) < 0) {
    H5Pclose(fapl);
    throw std::runtime_error("HDF5: setting MPI-IO file access failed");
  }
  return fapl;
#else
  throw std::logic_error("collective HDF5 files need a build with MPI and parallel HDF5");
#endif
}

hid_t collective_transfer() {
#if SHOCKBENCH_COLLECTIVE_HDF5
  const hid_t dxpl = checked(H5Pcreate(H5P_DATASET_XFER), "creating transfer properties");
  if (H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE) < 0) {
    H5Pclose(dxpl);
    throw std::runtime_error("HDF5: setting collective transfers failed");
  }
  return dxpl;
#else
  return H5P_DEFAULT;
#endif
}

}  // namespace shockbench::solver
