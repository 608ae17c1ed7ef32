// The output folder of a command is checked before anything runs, so a bad --out is bad input
// (one line, exit 2) and not a failure hours into a run.
#include <system_error>

#include "commands.hpp"
#include <unistd.h>

#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::app {

namespace fs = std::filesystem;

void require_writable_folder(const fs::path& folder, const std::string& option) {
  std::error_code ec;
  fs::path at = fs::absolute(folder, ec);
  if (ec) throw verification::ParameterError(option + ": " + folder.string() + ": " + ec.message());
  // The nearest ancestor that exists decides: it must be a folder we may write into.
  while (!at.empty() && !fs::exists(at, ec)) {
    if (at == at.parent_path()) break;
    at = at.parent_path();
  }
  if (!fs::is_directory(at, ec) && at == fs::absolute(folder, ec)) {
    throw verification::ParameterError(option + ": " + folder.string()
                                       + " is a file, not a folder");
  }
  if (!fs::is_directory(at, ec)) {
    throw verification::ParameterError(option + ": " + folder.string() + " lies below "
                                       + at.string() + ", which is not a folder");
  }
  if (::access(at.c_str(), W_OK | X_OK) != 0) {
    throw verification::ParameterError(option + ": " + at.string() + " is not writable, so "
                                       + folder.string() + " cannot be written");
  }
}

}  // namespace shockbench::app
