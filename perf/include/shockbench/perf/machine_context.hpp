#pragma once
// What a performance record says about where and how it was measured: the source commit, the
// CPU, the load on the machine. The parsers take the text of /proc files so they can be tested
// on known contents; the read_* functions read the live files.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace shockbench::perf {

// The first "model name" of /proc/cpuinfo (x86), else "Hardware"/"Processor"/"cpu model" (ARM,
// MIPS); "unknown" when none is present.
std::string cpu_model_from_cpuinfo(std::string_view cpuinfo);
// The 1, 5 and 15 minute load averages, the first three fields of /proc/loadavg; nullopt when the
// text does not start with three numbers.
std::optional<std::array<double, 3>> load_average_from_text(std::string_view loadavg);

std::string read_cpu_model();
std::optional<std::array<double, 3>> read_load_average();

// The git state of a source folder; commit "unknown" (and the rest empty) outside a repository
// or without git.
struct GitState {
  std::string commit = "unknown";  // full hash of HEAD
  std::string commit_date;         // ISO 8601 strict (%cI), committer's zone
  double commit_time = 0.0;        // the same instant in seconds since 1970 (%ct), for ordering
  bool dirty = false;              // tracked files differ from HEAD
};
GitState read_git_state(const std::filesystem::path& source_dir);

// Now, in UTC, as YYYY-MM-DDTHH:MM:SSZ.
std::string utc_now_iso8601();

}  // namespace shockbench::perf
