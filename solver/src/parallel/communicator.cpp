#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include <shockbench/solver/parallel/communicator.hpp>

#if SHOCKBENCH_HAVE_MPI
#include "parallel/mpi_handle.hpp"
#endif

namespace shockbench::solver {
namespace {

Communicator& world_instance() {
  static Communicator world;
  return world;
}

#if SHOCKBENCH_HAVE_MPI
void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

#endif

}  // namespace

const Communicator& Communicator::world() {
  return world_instance();
}

bool built_with_mpi() {
  return SHOCKBENCH_HAVE_MPI != 0;
}

bool MpiSession::launcher_variable(const std::string& name) {
  for (const char* prefix : {"OMPI_", "PMIX_", "PMI_", "HYDRA_"})
    if (name.rfind(prefix, 0) == 0) return true;
  return name == "SLURM_NTASKS" || name == "SLURM_PROCID";
}

bool MpiSession::launched() {
  // Open MPI, MPICH/Hydra, PMIx and Slurm set these in every process they start.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_NTASKS"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

MpiSession::MpiSession([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#if SHOCKBENCH_HAVE_MPI
  if (!launched()) return;
  int provided = 0;
  // OpenMP threads stay inside a rank and only the main thread calls MPI.
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
  Communicator& w = world_instance();
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size_);
#endif
}

MpiSession::~MpiSession() {
#if SHOCKBENCH_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void MpiSession::abort(int status) {
#if SHOCKBENCH_HAVE_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

std::vector<std::vector<double>> Communicator::all_gather(std::span<const double> values) const {
  std::vector<std::vector<double>> out(size_);
  if (size_ == 1) {
    out[0].assign(values.begin(), values.end());
    return out;
  }
#if SHOCKBENCH_HAVE_MPI
  const int mine = static_cast<int>(values.size());
  std::vector<int> counts(size_), offsets(size_);
  check(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, mpi(handle_)), "MPI_Allgather");
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  check(MPI_Allgatherv(values.data(), mine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                       MPI_DOUBLE, mpi(handle_)),
        "MPI_Allgatherv");
  for (int r = 0; r < size_; ++r)
    out[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
#endif
  return out;
}

std::vector<std::vector<double>> Communicator::gather(std::span<const double> values,
                                                      [[maybe_unused]] int root) const {
  if (size_ == 1) return {std::vector<double>(values.begin(), values.end())};
  std::vector<std::vector<double>> out;
#if SHOCKBENCH_HAVE_MPI
  const int mine = static_cast<int>(values.size());
  std::vector<int> counts(size_), offsets(size_);
  check(MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, root, mpi(handle_)), "MPI_Gather");
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<double> all(rank_ == root ? static_cast<std::size_t>(total) : 0);
  check(MPI_Gatherv(values.data(), mine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                    MPI_DOUBLE, root, mpi(handle_)),
        "MPI_Gatherv");
  if (rank_ == root) {
    out.resize(size_);
    for (int r = 0; r < size_; ++r)
      out[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  }
#endif
  return out;
}

void Communicator::sum(std::span<double> values) const {
  if (size_ == 1) return;
  const auto parts = all_gather(values);
  for (std::size_t k = 0; k < values.size(); ++k) {
    double s = 0.0;
    for (int r = 0; r < size_; ++r) s += parts[r][k];  // rank order: the same bits everywhere
    values[k] = s;
  }
}

double Communicator::sum(double value) const {
  sum(std::span<double>(&value, 1));
  return value;
}

std::int64_t Communicator::sum(std::int64_t value) const {
  if (size_ == 1) return value;
  std::int64_t total = value;
#if SHOCKBENCH_HAVE_MPI
  check(MPI_Allreduce(&value, &total, 1, MPI_INT64_T, MPI_SUM, mpi(handle_)), "MPI_Allreduce");
#endif
  return total;
}

void Communicator::sum(std::span<std::int64_t> values) const {
  if (size_ == 1 || values.empty()) return;
#if SHOCKBENCH_HAVE_MPI
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T,
                      MPI_SUM, mpi(handle_)),
        "MPI_Allreduce");
#endif
}

double Communicator::min(double value) const {
  return extreme(value, false);
}
double Communicator::max(double value) const {
  return extreme(value, true);
}

double Communicator::extreme(double value, [[maybe_unused]] bool largest) const {
  double out = value;
#if SHOCKBENCH_HAVE_MPI
  if (size_ > 1)
    check(MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, largest ? MPI_MAX : MPI_MIN, mpi(handle_)),
          "MPI_Allreduce");
#endif
  return out;
}

void Communicator::max(std::span<double> values) const {
  if (size_ == 1 || values.empty()) return;
#if SHOCKBENCH_HAVE_MPI
  // The largest value is exact: the reduction's order cannot change it.
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                      MPI_MAX, mpi(handle_)),
        "MPI_Allreduce");
#endif
}

bool Communicator::any(bool value) const {
  if (size_ == 1) return value;
  int in = value ? 1 : 0, out = in;
#if SHOCKBENCH_HAVE_MPI
  check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, mpi(handle_)), "MPI_Allreduce");
#endif
  return out != 0;
}

void Communicator::all_to_all(std::span<const double> send, std::span<const int> send_counts,
                              std::vector<double>& recv, std::vector<int>& recv_counts) const {
  if (static_cast<int>(send_counts.size()) != size_)
    throw std::invalid_argument("all_to_all: one send count per rank is needed");
  recv_counts.assign(size_, 0);
  if (size_ == 1) {
    recv.assign(send.begin(), send.end());
    recv_counts[0] = send_counts[0];
    return;
  }
#if SHOCKBENCH_HAVE_MPI
  std::vector<int> send_offsets(size_), recv_offsets(size_);
  int send_total = 0;
  for (int r = 0; r < size_; ++r) {
    send_offsets[r] = send_total;
    send_total += send_counts[r];
    if (r != rank_) bytes_sent_ += std::size_t(send_counts[r]) * sizeof(double);
  }
  if (static_cast<std::size_t>(send_total) != send.size())
    throw std::invalid_argument("all_to_all: the send counts do not add up to the buffer");
  check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, mpi(handle_)),
        "MPI_Alltoall");
  int recv_total = 0;
  for (int r = 0; r < size_; ++r) {
    recv_offsets[r] = recv_total;
    recv_total += recv_counts[r];
  }
  recv.resize(static_cast<std::size_t>(recv_total));
  check(MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_DOUBLE, recv.data(),
                      recv_counts.data(), recv_offsets.data(), MPI_DOUBLE, mpi(handle_)),
        "MPI_Alltoallv");
#endif
}

std::string Communicator::broadcast(const std::string& text, [[maybe_unused]] int root) const {
  if (size_ == 1) return text;
  std::string out = text;
#if SHOCKBENCH_HAVE_MPI
  long long length = static_cast<long long>(text.size());
  check(MPI_Bcast(&length, 1, MPI_LONG_LONG, root, mpi(handle_)), "MPI_Bcast");
  out.resize(static_cast<std::size_t>(length));
  check(MPI_Bcast(out.data(), static_cast<int>(length), MPI_CHAR, root, mpi(handle_)), "MPI_Bcast");
#endif
  return out;
}

void Communicator::barrier() const {
#if SHOCKBENCH_HAVE_MPI
  if (size_ > 1) MPI_Barrier(mpi(handle_));
#endif
}

void Communicator::wait_for_all() const {
#if SHOCKBENCH_HAVE_MPI
  if (size_ == 1) return;
  MPI_Request request;
  check(MPI_Ibarrier(mpi(handle_), &request), "MPI_Ibarrier");
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
#endif
}

Communicator Communicator::split([[maybe_unused]] int color) const {
  Communicator part;
#if SHOCKBENCH_HAVE_MPI
  if (size_ == 1) return *this;
  MPI_Comm comm;
  check(MPI_Comm_split(mpi(handle_), color, rank_, &comm), "MPI_Comm_split");
  part.handle_ = handle_of(comm);
  MPI_Comm_rank(comm, &part.rank_);
  MPI_Comm_size(comm, &part.size_);
#endif
  return part;
}

int Communicator::ranks_on_node() const {
  int n = 1;
#if SHOCKBENCH_HAVE_MPI
  if (size_ == 1) return 1;
  MPI_Comm node;
  check(MPI_Comm_split_type(mpi(handle_), MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node),
        "MPI_Comm_split_type");
  MPI_Comm_size(node, &n);
  MPI_Comm_free(&node);
#endif
  return n;
}

}  // namespace shockbench::solver
