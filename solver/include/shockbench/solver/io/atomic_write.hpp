#pragma once
// Atomic replacement of a file: write a temporary sibling, flush it to disk, rename it over the
// target, and flush the folder so that the rename itself survives a power loss. A crash or an
// exception at any point leaves the target as it was (POSIX rename is atomic within a file
// system), and the temporary is removed on failure.

#include <filesystem>
#include <functional>
#include <string_view>

namespace shockbench::solver {

// Path of the temporary file used for `target`: target + ".tmp." + the process id, so that
// concurrent writers (verify --jobs) never share one.
std::filesystem::path temporary_path(const std::filesystem::path& target);

// Calls write(temporary_path(target)), syncs the temporary, renames it to `target` and syncs
// the folder. Rethrows whatever write throws; throws std::runtime_error if a sync or the rename
// fails (the message names the temporary).
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes `contents` to `path` atomically (write_atomically), creating its parent folders.
// Throws std::runtime_error naming the file on failure; the target is then untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace shockbench::solver
