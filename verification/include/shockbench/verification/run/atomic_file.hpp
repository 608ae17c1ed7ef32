#pragma once
// Results are never left half-written: they go to a temporary file beside the target, which is
// renamed over it only once complete (rename is atomic within one file system).

#include <filesystem>
#include <string_view>

namespace shockbench::verification {

// Writes `contents` to `path` atomically, creating parent folders. Throws std::runtime_error
// naming the file on failure; the target is then untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace shockbench::verification
