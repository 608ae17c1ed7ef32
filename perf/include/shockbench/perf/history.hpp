#pragma once
// The history folder of performance records (default perf/history/): one JSON file per recorded
// run, append-only. Reading never fails on a bad file: a corrupt, empty or foreign file is listed
// with its reason and skipped, so one stray file cannot stop compare or the dashboard.

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <shockbench/perf/record.hpp>

namespace shockbench::perf {

struct SkippedFile {
  std::filesystem::path file;
  std::string reason;
};

struct PerfHistory {
  std::vector<PerfRecord> records;  // ordered by recorded_at, then file name (oldest first)
  std::vector<SkippedFile> skipped;
};

// Reads every regular, non-hidden file of `dir` (hidden ones such as .gitkeep are ignored).
// Throws std::runtime_error only when `dir` is missing or not a folder.
PerfHistory read_perf_history(const std::filesystem::path& dir);

// One line per skipped file: "skipped <file>: <reason>".
void report_skipped(const PerfHistory& history, std::ostream& out);

// The records ordered by commit date (then recorded_at): the x axis of the dashboard.
std::vector<const PerfRecord*> by_commit_date(const PerfHistory& history);

// File name stem of a record: 20261214T021500Z-<first 10 hex digits of commit>[-dirty], from
// recorded_at in the ISO form YYYY-MM-DDTHH:MM:SSZ. Throws std::invalid_argument otherwise.
std::string record_file_stem(std::string_view recorded_at, std::string_view commit, bool dirty);

// Writes `contents` as a new file <dir>/<stem>.json, or <stem>-2.json, -3, ... when taken: a
// record is never overwritten. The file appears complete or not at all (temporary + hard link).
// Returns the path written; throws std::runtime_error naming the file on failure.
std::filesystem::path write_new_record(const std::filesystem::path& dir, std::string_view stem,
                                       std::string_view contents);

}  // namespace shockbench::perf
