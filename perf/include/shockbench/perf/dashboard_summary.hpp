#pragma once
// The data of the performance dashboard, computed here so that the medians, quartiles, control
// normalisation and regression verdicts have one definition (perf/compare.hpp) and the Python
// page (reports/shockbench_reports/perf_dashboard.py) only draws them.
//
// perf_summary.json:
//   {"schema": "shockbench-perf-summary", "version": 1, "options": {threshold, alpha, metric},
//    "history": DIR, "skipped": [{"file", "reason"}],
//    "records": [{"index", "file", "commit", "commit_date", "recorded_at", "dirty", "cpu_model",
//                 "threads", "load_average_before", "load_average_after", "control_ns"}],
//                 ordered by commit date, then recorded_at
//    "control_reference_ns": control time of the newest record,
//    "benchmarks": [{"name", "suite", "family", "control", "quantity", "unit", "target",
//       "points": [{"record", "n", "median", "q1", "q3",
//                   "normalised": {"median", "q1", "q3"} | null,
//                   "vs_previous": {"record", "ratio", "p_value", "verdict",
//                                   "normalised_ratio", "normalised_p_value",
//                                   "normalised_verdict"} | null}],
//       "errors": [{"record", "message"}]}],
//    "targets": [{"label", "benchmark", "baseline", "quantity", "unit", "kind": "max" |
//                 "min_speedup", "bound", "series": [{"record", "value", "met"}],
//                 "latest": {"record", "value", "met"} | null}],
//    "regressions": [{"benchmark", "record", "previous", "ratio", "p_value", "normalised"}]}
//
// Plotted values are the benchmark's target quantity in the target's unit when it has a "max"
// target (e.g. ns/pair), else the metric in ns per iteration. Normalised values are rescaled to
// the machine speed of the newest record: value * control_reference_ns / control_ns(record), so
// the newest point is the same in both panels. Verdicts compare each record with the previous
// record that has the benchmark, on the metric, raw and normalised.

#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/perf/compare.hpp>
#include <shockbench/perf/history.hpp>
#include <shockbench/perf/targets.hpp>

namespace shockbench::perf {

// "kernel_value_gradient" for "kernel_value_gradient/cubic/3D": one plot per family.
std::string benchmark_family(const std::string& name);

nlohmann::json dashboard_summary(const PerfHistory& history, const std::vector<PerfTarget>& targets,
                                 const CompareOptions& options);

}  // namespace shockbench::perf
