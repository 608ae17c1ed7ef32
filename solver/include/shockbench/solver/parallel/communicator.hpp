#pragma once
// The ranks of a run and the collective operations a decomposed Simulation needs, over MPI
// (docs/architecture.md, "MPI"). The program is the same with and without a launcher: MPI is
// initialised only when the process was started by one (mpirun, mpiexec, srun), otherwise the
// world is one rank and no MPI call is made.
//
// Sums are deterministic: every rank's part is gathered to every rank and added in rank order,
// so the result does not depend on message arrival and is the same on every rank.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace shockbench::solver {

class Communicator {
 public:
  // The world of this process: one rank unless MPI was initialised by an MpiSession.
  static const Communicator& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool parallel() const { return size_ > 1; }
  bool root() const { return rank_ == 0; }

  double sum(double value) const;
  void sum(std::span<double> values) const;  // element-wise, in place
  std::int64_t sum(std::int64_t value) const;
  // Element-wise, in place; integer sums are exact in any order, so one reduction does.
  void sum(std::span<std::int64_t> values) const;
  double min(double value) const;
  double max(double value) const;
  void max(std::span<double> values) const;  // element-wise, in place
  bool any(bool value) const;
  bool all(bool value) const { return !any(!value); }
  // Every rank's values, in rank order (counts may differ).
  std::vector<std::vector<double>> all_gather(std::span<const double> values) const;
  // Every rank's values on the root, in rank order (empty elsewhere).
  std::vector<std::vector<double>> gather(std::span<const double> values, int root) const;
  // send holds the parts for ranks 0, 1, ... back to back, send_counts[r] values for rank r;
  // recv receives what every rank sent here in source-rank order, recv_counts[r] from rank r.
  // The output vectors keep their capacity, so a caller that owns them allocates once.
  void all_to_all(std::span<const double> send, std::span<const int> send_counts,
                  std::vector<double>& recv, std::vector<int>& recv_counts) const;
  // The root's text on every rank.
  std::string broadcast(const std::string& text, int root) const;
  void barrier() const;
  // A barrier that sleeps while it waits, for a rank that may wait minutes for the others (a
  // spinning wait would take a core from a neighbour's run).
  void wait_for_all() const;
  // How many ranks of this world share this rank's machine (1 without MPI).
  int ranks_on_node() const;
  // The ranks of the same colour as a communicator of their own, in rank order (collective). It
  // lives as long as the program: a group made once, for a suite's runs.
  Communicator split(int color) const;

  // The MPI communicator as an integer (0: the world; see src/parallel/mpi_handle.hpp), for the
  // MPI-IO file access of parallel HDF5.
  std::uintptr_t native_handle() const { return handle_; }

  // Bytes this rank has sent through all_to_all since it began (the halo and migration traffic).
  std::size_t bytes_sent() const { return bytes_sent_; }

 private:
  friend class MpiSession;
  double extreme(double value, bool largest) const;
  int rank_ = 0;
  int size_ = 1;
  std::uintptr_t handle_ = 0;  // the MPI communicator (0: the world), see communicator.cpp
  mutable std::size_t bytes_sent_ = 0;
};

// Initialises MPI for the life of the program when a launcher started it; finalises it at the
// end. Construct one in main, before anything asks for Communicator::world().
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // True when the environment says a launcher started this process.
  static bool launched();
  // Whether an environment variable is one a launcher sets for its processes: a program this
  // rank starts must not see them, or it would take itself for a rank of this job.
  static bool launcher_variable(const std::string& name);
  // Ends every rank at once with `status` (a rank that cannot go on).
  [[noreturn]] static void abort(int status);

 private:
  bool initialised_ = false;
};

// Whether the build has MPI (SHOCKBENCH_MPI).
bool built_with_mpi();

}  // namespace shockbench::solver
