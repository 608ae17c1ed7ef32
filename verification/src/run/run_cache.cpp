#include <fstream>
#include <sstream>

#include <unistd.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/verification/config/text_hash.hpp>
#include <shockbench/verification/run/run_cache.hpp>

namespace shockbench::verification {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

RunOutcome read_run_folder(const std::filesystem::path& folder) {
  RunOutcome o;
  o.folder = folder;
  o.run = nlohmann::json::parse(slurp(folder / "run.json"));
  o.ok = o.run.value("status", "") == "ok";
  if (o.ok) {
    o.errors = read_errors_file(folder);
    o.metrics = nlohmann::json::parse(slurp(folder / "metrics.json"));
  } else {
    o.error = o.run.value("error", "");
  }
  return o;
}

bool finished_run_matches(const std::filesystem::path& folder, const std::string& hash) {
  std::ifstream in(folder / "run.json");
  if (!in) return false;
  try {
    const auto run = nlohmann::json::parse(in);
    return run.value("status", "") == "ok" && run.value("configuration_hash", "") == hash
           && std::filesystem::exists(folder / "errors.json")
           && std::filesystem::exists(folder / "metrics.json");
  } catch (const std::exception&) {
    return false;  // a damaged file is run again
  }
}

RunCache::RunCache(std::filesystem::path root, CaseLibrary library)
    : root_(std::move(root)), library_(std::move(library)) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto size = std::filesystem::file_size(exe, ec);
    const auto time = std::filesystem::last_write_time(exe, ec).time_since_epoch().count();
    stamp_ = exe.string() + ":" + std::to_string(size) + ":" + std::to_string(time);
  }
}

RunOutcome RunCache::get(const CaseRequest& request) {
  std::string key = stamp_;
  for (const auto& o : request.overrides) key += "|" + o;
  const auto base = root_ / fnv1a_hex(key);
  const int dim = resolve_dimension(library_, request);
  const auto folder =
      base / run_folder_name(request.case_name, dim, request.variant, request.resolution);
  const auto current = [&] {
    return !stamp_.empty() && std::filesystem::exists(folder / "run.json")
           && std::filesystem::exists(folder / "stamp") && slurp(folder / "stamp") == stamp_;
  };
  if (current()) return read_run_folder(folder);
  // Run in a folder of this process's own, then rename it into place: gates run side by side
  // (ctest -j) and may need the same run; a directory rename is atomic, so a reader sees either
  // no run or a complete one, and the second finisher simply uses the first one's. Only a stale
  // folder is removed: removing a current one could empty it under a reader.
  RunOptions options;
  options.out_root = base / (".tmp." + std::to_string(::getpid()));
  options.quiet = true;
  options.snapshots = false;
  RunOutcome outcome = run_case(library_, request, options);
  if (!stamp_.empty()) solver::write_file_atomically(outcome.folder / "stamp", stamp_);
  std::error_code ec;
  if (!current()) {
    std::filesystem::remove_all(folder, ec);
    std::filesystem::rename(outcome.folder, folder, ec);
  }
  std::filesystem::remove_all(options.out_root, ec);
  if (std::filesystem::exists(folder / "run.json")) return read_run_folder(folder);
  return outcome;
}

}  // namespace shockbench::verification
