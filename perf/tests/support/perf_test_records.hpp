#pragma once
// Synthetic performance records for the perf tests: the JSON of a record file (the layout
// `shockbench perf record` writes, with Google Benchmark entries per repetition plus the
// aggregates it adds), so the tests go through the real parser. No benchmark is run.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <shockbench/perf/record.hpp>
#include <shockbench/testing/files.hpp>

namespace shockbench::testing {

struct SyntheticBenchmark {
  std::string name;
  std::string suite;
  std::vector<double> cpu_ns;  // per repetition; real_time is twice that (a loaded machine)
  std::string counter;         // optional user counter, cpu_ns * counter_factor
  double counter_factor = 0.0;
  SyntheticBenchmark(std::string name_, std::string suite_, std::vector<double> cpu_ns_,
                     std::string counter_ = {}, double counter_factor_ = 0.0)
      : name(std::move(name_)),
        suite(std::move(suite_)),
        cpu_ns(std::move(cpu_ns_)),
        counter(std::move(counter_)),
        counter_factor(counter_factor_) {}
};

// One Google Benchmark document for one suite: an "iteration" entry per repetition, then a
// "median" aggregate (which the reader must drop).
inline nlohmann::json google_benchmark_json(const std::vector<SyntheticBenchmark>& benchmarks) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& b : benchmarks) {
    for (std::size_t i = 0; i < b.cpu_ns.size(); ++i) {
      nlohmann::json e = {{"name", b.name},          {"run_name", b.name},
                          {"run_type", "iteration"}, {"repetitions", b.cpu_ns.size()},
                          {"repetition_index", i},   {"threads", 1},
                          {"iterations", 1000},      {"real_time", 2 * b.cpu_ns[i]},
                          {"cpu_time", b.cpu_ns[i]}, {"time_unit", "ns"}};
      if (!b.counter.empty()) e[b.counter] = b.cpu_ns[i] * b.counter_factor;
      list.push_back(e);
    }
    list.push_back({{"name", b.name + "_median"},
                    {"run_name", b.name},
                    {"run_type", "aggregate"},
                    {"aggregate_name", "median"},
                    {"real_time", 1.0},
                    {"cpu_time", 1.0},
                    {"time_unit", "ns"},
                    {"iterations", b.cpu_ns.size()}});
  }
  return {{"context", {{"date", "2026-12-14T00:00:00+00:00"}}}, {"benchmarks", list}};
}

// A whole record; benchmarks are grouped into suites by their suite field.
inline nlohmann::json record_json(const std::string& recorded_at, const std::string& commit,
                                  double commit_time,
                                  const std::vector<SyntheticBenchmark>& benchmarks) {
  std::vector<std::string> suite_names;
  for (const auto& b : benchmarks) {
    bool known = false;
    for (const auto& s : suite_names) known = known || s == b.suite;
    if (!known) suite_names.push_back(b.suite);
  }
  nlohmann::json suites = nlohmann::json::array();
  for (const auto& s : suite_names) {
    std::vector<SyntheticBenchmark> in_suite;
    for (const auto& b : benchmarks) {
      if (b.suite == s) in_suite.push_back(b);
    }
    suites.push_back({{"suite", s},
                      {"executable", "bench_" + s},
                      {"exit_status", 0},
                      {"google_benchmark", google_benchmark_json(in_suite)}});
  }
  return {{perf::perf_record_marker, perf::perf_record_schema},
          {"recorded_at", recorded_at},
          {"context",
           {{"git_commit", commit},
            {"git_commit_date", "2026-12-14T00:00:00+00:00"},
            {"git_commit_time", commit_time},
            {"git_dirty", false},
            {"cpu_model", "Test CPU"},
            {"threads", 1}}},
          {"options", {{"repetitions", 5}}},
          {"suites", suites}};
}

inline perf::PerfRecord record(const std::string& recorded_at, const std::string& commit,
                               double commit_time,
                               const std::vector<SyntheticBenchmark>& benchmarks) {
  return perf::perf_record_from_json(record_json(recorded_at, commit, commit_time, benchmarks));
}

}  // namespace shockbench::testing
