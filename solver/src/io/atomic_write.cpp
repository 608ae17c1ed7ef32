// Temporary-then-rename file replacement (atomic_write.hpp).

#include "io/atomic_write.hpp"

#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace shockbench::solver {
namespace {

// Forces the temporary's data to disk before the rename makes it visible, so that a power loss
// cannot leave a renamed but empty file.
void sync_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw std::runtime_error("reopening the temporary file " + path.filename().string()
                             + " to sync it failed");
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0)
    throw std::runtime_error("syncing the temporary file " + path.filename().string() + " failed");
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& target) {
  std::filesystem::path tmp = target;
  tmp += ".tmp";
  return tmp;
}

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path tmp = temporary_path(target);
  std::error_code ignored;
  try {
    write(tmp);
    sync_file(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("renaming the temporary file failed (" + ec.message() + ")");
  }
}

}  // namespace shockbench::solver
