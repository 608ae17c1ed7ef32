#pragma once
// Atomic replacement of a file: write a temporary sibling, flush it to disk, rename it over the
// target. A crash or an exception at any point leaves the target as it was (POSIX rename is
// atomic within a file system), and the temporary is removed on failure.

#include <filesystem>
#include <functional>

namespace shockbench::solver {

// Path of the temporary file used for `target`: target + ".tmp".
std::filesystem::path temporary_path(const std::filesystem::path& target);

// Calls write(temporary_path(target)), syncs the temporary and renames it to `target`.
// Rethrows whatever write throws; throws std::runtime_error if the sync or the rename fails
// (the caller adds the file name).
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

}  // namespace shockbench::solver
