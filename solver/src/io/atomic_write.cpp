#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <shockbench/solver/io/atomic_write.hpp>

namespace shockbench::solver {
namespace {

// Forces a file's data (or a folder's entries) to disk; `what` names it in the message. A file
// system that cannot sync folders says EINVAL: there is nothing more to be done there.
void sync_path(const std::filesystem::path& path, int flags, const std::string& what) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw std::runtime_error("reopening " + what + " to sync it failed");
  const int status = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (status != 0 && !((flags & O_DIRECTORY) != 0 && error == EINVAL)) {
    throw std::runtime_error("syncing " + what + " failed");
  }
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& target) {
  std::filesystem::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path tmp = temporary_path(target);
  std::error_code ignored;
  try {
    write(tmp);
    // The data must be on disk before the rename makes it visible, so that a power loss cannot
    // leave a renamed but empty file.
    sync_path(tmp, O_RDONLY, "the temporary file " + tmp.filename().string());
  } catch (...) {
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("renaming the temporary file " + tmp.filename().string() + " failed ("
                             + ec.message() + ")");
  }
  // The rename is an entry of the folder: until the folder is synced it may be lost.
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  sync_path(folder, O_RDONLY | O_DIRECTORY, "the folder of " + target.filename().string());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw std::runtime_error(path.string() + ": cannot create its folder: " + ec.message());
  }
  try {
    write_atomically(path, [&](const fs::path& temporary) {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot open " + temporary.filename().string());
      out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
      out.flush();
      if (!out) throw std::runtime_error("write failed");
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace shockbench::solver
