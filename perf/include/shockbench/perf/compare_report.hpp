#pragma once
// `shockbench perf compare` output: a table for people and JSON for tools, from one
// PerfComparison (perf/compare.hpp), so both always say the same.
//
// Text: a header naming both records, one row per benchmark (benchmark, base median, new median,
// ratio new/base, p-value, verdict, notes), then the summary line
//   "summary: S slower, F faster, U unchanged of N compared ..."
// JSON: {"base": {...}, "new": {...}, "options": {...}, "benchmarks": [{"name", "suite",
//   "control", "normalised", "base": {"n", "median", "q1", "q3"}, "new": {...}, "ratio",
//   "u1", "p_value", "exact", "enough_repetitions", "verdict"}], "only_in_base", "only_in_new",
//   "failed", "summary": {"slower", "faster", "unchanged", "regression"}}
// Medians are in ns per iteration, or in units of the record's control time when normalised.

#include <string>

#include <nlohmann/json.hpp>

#include <shockbench/perf/compare.hpp>

namespace shockbench::perf {

// A time in ns with three significant digits and a unit: "812 ns", "8.03 us", "1.25 s".
std::string format_duration_ns(double ns);

std::string comparison_text(const PerfComparison& comparison, const PerfRecord& base,
                            const PerfRecord& next);
nlohmann::json comparison_json(const PerfComparison& comparison, const PerfRecord& base,
                               const PerfRecord& next);
// The part of a record that identifies it: file, commit, commit date, recorded_at, control time.
nlohmann::json record_identity(const PerfRecord& record, double control_ns);

}  // namespace shockbench::perf
