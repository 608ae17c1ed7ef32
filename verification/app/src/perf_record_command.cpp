// `shockbench perf record`: runs the benchmark suites with repetitions, always with the control
// suite, and appends one record (Google Benchmark's JSON + the context) to the history folder.
// Progress and the suites' console output go to standard error; standard output gets the table
// of medians and the path written.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "perf_paths.hpp"
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <shockbench/perf/compare.hpp>
#include <shockbench/perf/compare_report.hpp>
#include <shockbench/perf/history.hpp>
#include <shockbench/perf/machine_context.hpp>
#include <shockbench/perf/record.hpp>
#include <shockbench/perf/sample_statistics.hpp>
#include <shockbench/perf/suites.hpp>

namespace shockbench::app {
namespace {

namespace fs = std::filesystem;
namespace ver = shockbench::verification;
namespace perf = shockbench::perf;
using nlohmann::json;

struct RecordOptions {
  std::string filter;
  int repetitions = 5;
  std::string history = default_history_dir();
  std::vector<std::string> suites;
  std::string bin;
  int threads = 1;
  std::optional<double> min_time;
};

json load_json(const std::optional<std::array<double, 3>>& load) {
  return load ? json(*load) : json();
}

json build_context(const perf::GitState& git, int threads) {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return {{"git_commit", git.commit},
          {"git_commit_date", git.commit_date},
          {"git_commit_time", git.commit_time},
          {"git_dirty", git.dirty},
          {"compiler", SHOCKBENCH_CXX_COMPILER},
          {"build_type", SHOCKBENCH_BUILD_TYPE},
          {"cxx_flags", SHOCKBENCH_CXX_FLAGS},
          {"hot_flags", SHOCKBENCH_HOT_FLAGS},
          {"cpu_model", perf::read_cpu_model()},
          {"logical_cpus", std::thread::hardware_concurrency()},
          {"threads", threads},
          {"threads_note", "OMP_NUM_THREADS of every suite process"},
          {"host", host}};
}

// The medians of what was just recorded, one line per benchmark.
std::string record_table(const perf::PerfRecord& record) {
  std::size_t width = 9;
  for (const auto& b : record.benchmarks) width = std::max(width, b.name.size());
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %4s  %12s  %25s\n", static_cast<int>(width), "benchmark",
                "reps", "cpu median", "interquartile range");
  out += line;
  for (const auto& b : record.benchmarks) {
    if (!b.error.empty() || b.cpu_time_ns.empty()) {
      std::snprintf(line, sizeof line, "%-*s  failed: %s\n", static_cast<int>(width),
                    b.name.c_str(), b.error.c_str());
      out += line;
      continue;
    }
    const auto s = perf::summarize(b.cpu_time_ns);
    const std::string iqr =
        perf::format_duration_ns(s.q1) + " .. " + perf::format_duration_ns(s.q3);
    std::snprintf(line, sizeof line, "%-*s  %4zu  %12s  %25s\n", static_cast<int>(width),
                  b.name.c_str(), s.n, perf::format_duration_ns(s.median).c_str(), iqr.c_str());
    out += line;
  }
  return out;
}

int run_record(const RecordOptions& o) {
  if (o.repetitions < 1) throw std::invalid_argument("--repetitions: must be >= 1");
  if (o.threads < 1) throw std::invalid_argument("--threads: must be >= 1");
  if (o.min_time && !(*o.min_time > 0)) throw std::invalid_argument("--min-time: must be > 0");
  // Before the suites run for minutes: a history that cannot take the record is bad input.
  require_writable_folder(o.history, "--history");
  const fs::path bin = o.bin.empty() ? executable_dir() : fs::path(o.bin);
  std::error_code ec;
  if (!fs::is_directory(bin, ec))
    throw std::invalid_argument("--bin: " + bin.string() + " is not a folder");
  const auto suites = perf::select_suites(perf::find_benchmark_suites(bin), o.suites);

  const std::string recorded_at = perf::utc_now_iso8601();
  const perf::GitState git = perf::read_git_state(source_dir());
  json context = build_context(git, o.threads);
  context["load_average_before"] = load_json(perf::read_load_average());
  std::cerr << "perf record: commit " << git.commit.substr(0, 10) << (git.dirty ? " (dirty)" : "")
            << ", " << o.repetitions << " repetitions, OMP_NUM_THREADS=" << o.threads
            << (o.filter.empty() ? std::string() : ", filter '" + o.filter + "'") << "\n";

  json suites_json = json::array();
  std::vector<std::string> failures;
  for (const auto& suite : suites) {
    perf::BenchmarkRunOptions so;
    so.repetitions = o.repetitions;
    so.min_time = o.min_time;
    so.threads = o.threads;
    so.scratch = fs::temp_directory_path();
    const bool control = suite.name == perf::control_suite;
    so.filter = control ? std::string() : o.filter;  // the control always runs whole
    if (!so.filter.empty()) {
      std::vector<std::string> selected;
      try {
        selected = perf::list_suite_benchmarks(suite, so.filter);
      } catch (const std::runtime_error& e) {
        throw std::invalid_argument("--filter: '" + so.filter + "': " + e.what());
      }
      if (selected.empty()) {
        std::cerr << "perf record: bench_" << suite.name << ": no benchmark matches the filter, "
                  << "not run\n";
        continue;
      }
    }
    std::cerr << "perf record: running bench_" << suite.name << "\n";
    const auto run = perf::run_suite(suite, so);
    if (!run.error.empty()) failures.push_back("bench_" + suite.name + " " + run.error);
    for (const auto& f : run.failed_benchmarks) failures.push_back("bench_" + suite.name + " " + f);
    suites_json.push_back({{"suite", suite.name},
                           {"executable", suite.executable.filename().string()},
                           {"exit_status", run.exit_status},
                           {"filter", so.filter},
                           {"error", run.error},
                           {"google_benchmark", run.google_benchmark}});
  }
  context["load_average_after"] = load_json(perf::read_load_average());

  json options = {{"repetitions", o.repetitions},
                  {"filter", o.filter},
                  {"min_time", o.min_time ? json(*o.min_time) : json()},
                  {"suites", o.suites}};
  json record = {{perf::perf_record_marker, perf::perf_record_schema},
                 {"recorded_at", recorded_at},
                 {"context", context},
                 {"options", options},
                 {"suites", suites_json}};
  // What is written must read back: parse it before it joins the history.
  const perf::PerfRecord parsed = perf::perf_record_from_json(record);
  const fs::path file = perf::write_new_record(
      o.history, perf::record_file_stem(recorded_at, git.commit, git.dirty), record.dump(1) + "\n");

  std::cout << record_table(parsed);
  const double control = perf::control_time(parsed, perf::PerfMetric::cpu_time);
  std::cout << "control time (geometric mean of the control medians, cpu_time): "
            << perf::format_duration_ns(control) << "\n";
  const auto& before = context["load_average_before"];
  const auto& after = context["load_average_after"];
  if (before.is_array() && after.is_array()) {
    std::cout << "load average (1 min) before " << before[0].get<double>() << ", after "
              << after[0].get<double>() << " on " << std::thread::hardware_concurrency()
              << " logical CPUs\n";
  }
  for (const auto& f : failures) std::cout << "FAILED: " << f << "\n";
  std::cout << "wrote " << file.string() << "\n";
  return failures.empty() ? 0 : 1;
}

}  // namespace

void add_perf_record(CLI::App& perf) {
  auto o = std::make_shared<RecordOptions>();
  auto* cmd = perf.add_subcommand(
      "record",
      "Run every benchmark suite bench_* (next to this program, or --bin DIR) with repetitions, "
      "together with the control suite bench_control, and add one record to the history. "
      "Suites run with OMP_NUM_THREADS=1 unless --threads says otherwise.");
  cmd->add_option("--filter", o->filter,
                  "Only benchmarks whose name matches REGEX (Google Benchmark's "
                  "--benchmark_filter); the control suite always runs whole");
  cmd->add_option("--repetitions", o->repetitions, "Repetitions of each benchmark, >= 1")
      ->capture_default_str();
  cmd->add_option("--history", o->history, "History folder (one JSON file per record)")
      ->capture_default_str();
  cmd->add_option("--suites", o->suites,
                  "Comma-separated suite names (kernels,reference,...); default: all found")
      ->delimiter(',');
  cmd->add_option("--bin", o->bin, "Folder with the bench_* executables (default: this program's)");
  cmd->add_option("--threads", o->threads, "OMP_NUM_THREADS for the suites, >= 1")
      ->capture_default_str();
  cmd->add_option("--min-time", o->min_time,
                  "Minimum seconds per repetition (Google Benchmark's --benchmark_min_time)");
  cmd->callback([o] {
    try {
      set_exit_status(run_record(*o));
    } catch (const std::invalid_argument& e) {
      std::cerr << "shockbench perf record: " << e.what() << "\n";
      set_exit_status(2);
    } catch (const std::exception& e) {
      std::cerr << "shockbench perf record: " << e.what() << "\n";
      set_exit_status(1);
    }
  });
}

}  // namespace shockbench::app
