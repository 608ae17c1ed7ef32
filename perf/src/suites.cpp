#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <shockbench/perf/record.hpp>
#include <shockbench/perf/suites.hpp>
#include <shockbench/verification/suite/process.hpp>

namespace shockbench::perf {

namespace fs = std::filesystem;

std::vector<BenchmarkSuite> find_benchmark_suites(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir.string() + ": not a folder");
  std::vector<BenchmarkSuite> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("bench_", 0) != 0 || file.size() <= 6) continue;
    if (!entry.is_regular_file() || ::access(entry.path().c_str(), X_OK) != 0) continue;
    out.push_back({file.substr(6), entry.path()});
  }
  std::sort(out.begin(), out.end(), [](const BenchmarkSuite& a, const BenchmarkSuite& b) {
    const bool ca = a.name == control_suite, cb = b.name == control_suite;
    if (ca != cb) return ca;
    return a.name < b.name;
  });
  return out;
}

std::vector<BenchmarkSuite> select_suites(const std::vector<BenchmarkSuite>& found,
                                          const std::vector<std::string>& names) {
  std::string available;
  const BenchmarkSuite* control = nullptr;
  for (const auto& s : found) {
    available += (available.empty() ? "" : ", ") + s.name;
    if (s.name == control_suite) control = &s;
  }
  if (!control) {
    throw std::invalid_argument("the control suite bench_control was not found (found: "
                                + (available.empty() ? std::string("none") : available)
                                + "); build it with the target bench_control");
  }
  if (names.empty()) return found;
  std::vector<BenchmarkSuite> out{*control};
  for (const auto& n : names) {
    if (n == control_suite) continue;
    const auto it = std::find_if(found.begin(), found.end(),
                                 [&](const BenchmarkSuite& s) { return s.name == n; });
    if (it == found.end()) {
      throw std::invalid_argument("--suites: '" + n + "' not found (found: " + available + ")");
    }
    if (std::none_of(out.begin(), out.end(),
                     [&](const BenchmarkSuite& s) { return s.name == n; })) {
      out.push_back(*it);
    }
  }
  return out;
}

std::vector<std::string> suite_arguments(const BenchmarkRunOptions& options,
                                         const fs::path& out_file) {
  std::vector<std::string> args{"--benchmark_repetitions=" + std::to_string(options.repetitions),
                                "--benchmark_display_aggregates_only=true",
                                "--benchmark_out=" + out_file.string(),
                                "--benchmark_out_format=json"};
  if (!options.filter.empty()) args.push_back("--benchmark_filter=" + options.filter);
  if (options.min_time) {
    std::ostringstream s;
    s << *options.min_time;
    args.push_back("--benchmark_min_time=" + s.str());
  }
  return args;
}

std::vector<std::string> list_suite_benchmarks(const BenchmarkSuite& suite,
                                               const std::string& filter) {
  verification::ProcessOptions o;
  o.capture_stdout = true;
  o.quiet_stderr = true;
  std::vector<std::string> argv{suite.executable.string(), "--benchmark_list_tests=true"};
  if (!filter.empty()) argv.push_back("--benchmark_filter=" + filter);
  const auto r = verification::run_process(argv, o);
  if (r.status != 0) {
    throw std::runtime_error(suite.executable.filename().string()
                             + ": --benchmark_list_tests failed with status "
                             + std::to_string(r.status));
  }
  std::vector<std::string> names;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) names.push_back(line);
  }
  return names;
}

SuiteRun run_suite(const BenchmarkSuite& suite, const BenchmarkRunOptions& options) {
  SuiteRun run;
  const fs::path out_file =
      options.scratch
      / ("shockbench-perf-" + std::to_string(::getpid()) + "-" + suite.name + ".json");
  std::error_code ec;
  fs::remove(out_file, ec);
  std::vector<std::string> argv{suite.executable.string()};
  for (auto& a : suite_arguments(options, out_file)) argv.push_back(std::move(a));
  verification::ProcessOptions o;
  o.stdout_to_stderr = true;
  o.environment = {{"OMP_NUM_THREADS", std::to_string(options.threads)}};
  run.exit_status = verification::run_process(argv, o).status;
  std::ifstream in(out_file);
  if (in) {
    std::stringstream text;
    text << in.rdbuf();
    try {
      run.google_benchmark = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& e) {
      run.error = "its JSON output does not parse: " + std::string(e.what());
    }
  } else {
    run.error = "wrote no JSON output";
  }
  fs::remove(out_file, ec);
  // Google Benchmark writes the absolute path of the executable; the record keeps its name only,
  // so a history committed to the repository does not carry the paths of the recording machine.
  if (run.google_benchmark.is_object() && run.google_benchmark.contains("context")
      && run.google_benchmark["context"].is_object()) {
    auto& context = run.google_benchmark["context"];
    if (context.contains("executable") && context["executable"].is_string()) {
      context["executable"] =
          fs::path(context["executable"].get<std::string>()).filename().string();
    }
  }
  if (run.exit_status != 0) {
    run.error = "exited with status " + std::to_string(run.exit_status)
                + (run.error.empty() ? "" : "; " + run.error);
  }
  if (run.google_benchmark.is_object() && run.google_benchmark.contains("benchmarks")
      && run.google_benchmark["benchmarks"].is_array()) {
    for (const auto& b : run.google_benchmark["benchmarks"]) {
      const auto flag = b.is_object() ? b.find("error_occurred") : b.end();
      if (flag != b.end() && flag->is_boolean() && flag->get<bool>()) {
        const auto name = b.find("name");
        const auto message = b.find("error_message");
        run.failed_benchmarks.push_back(
            (name != b.end() && name->is_string() ? name->get<std::string>() : "?") + ": "
            + (message != b.end() && message->is_string() ? message->get<std::string>() : ""));
      }
    }
  } else if (run.error.empty()) {
    run.error = "its JSON output has no benchmarks array";
  }
  return run;
}

}  // namespace shockbench::perf
