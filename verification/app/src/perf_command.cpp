// `shockbench perf record|compare|dashboard`: performance history, noise-aware comparison and
// the dashboard (README "Performance"). This file registers the three and implements compare
// and dashboard; record is in perf_record_command.cpp.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <string>

#include "commands.hpp"
#include "perf_paths.hpp"
#include <nlohmann/json.hpp>

#include <shockbench/perf/compare.hpp>
#include <shockbench/perf/compare_report.hpp>
#include <shockbench/perf/dashboard_summary.hpp>
#include <shockbench/perf/history.hpp>
#include <shockbench/perf/targets.hpp>
#include <shockbench/solver/io/atomic_write.hpp>

namespace shockbench::app {
namespace {

namespace fs = std::filesystem;
namespace ver = shockbench::verification;
namespace perf = shockbench::perf;

struct CompareCli {
  std::string base = "-2", next = "-1";
  std::string history = default_history_dir();
  double threshold = 0.05, alpha = 0.05;
  std::string metric = "cpu_time";
  std::string format = "text";
  bool normalised = false;
};

// A record named on the command line: an index into the history (0 oldest, -1 newest) or a file.
perf::PerfRecord resolve_record(const std::string& what, const std::string& arg,
                                const std::string& history_dir,
                                std::optional<perf::PerfHistory>& history) {
  static const std::regex index_pattern("[-+]?[0-9]+");
  if (std::regex_match(arg, index_pattern)) {
    if (!history) {
      history = perf::read_perf_history(history_dir);
      perf::report_skipped(*history, std::cerr);
    }
    const long n = static_cast<long>(history->records.size());
    const long i = std::stol(arg);
    const long k = i < 0 ? n + i : i;
    if (k < 0 || k >= n) {
      throw std::invalid_argument(what + ": index " + arg + " is outside the history " + history_dir
                                  + " of " + std::to_string(n) + " record(s) (allowed: 0.."
                                  + std::to_string(n - 1) + " or -1..-" + std::to_string(n) + ")");
    }
    return history->records[static_cast<std::size_t>(k)];
  }
  try {
    return perf::read_perf_record(arg);
  } catch (const perf::PerfRecordError& e) {
    throw std::invalid_argument(what + ": " + arg + ": " + e.what());
  }
}

int run_compare(const CompareCli& c) {
  if (c.format != "text" && c.format != "json") {
    throw std::invalid_argument("--format: '" + c.format
                                + "' is not allowed (allowed: text, json)");
  }
  perf::CompareOptions options;
  options.threshold = c.threshold;
  options.alpha = c.alpha;
  options.metric = perf::parse_metric(c.metric);
  options.normalised = c.normalised;
  options.validate();
  std::optional<perf::PerfHistory> history;
  const auto base = resolve_record("BASE", c.base, c.history, history);
  const auto next = resolve_record("NEW", c.next, c.history, history);
  const auto comparison = perf::compare_records(base, next, options);
  if (c.format == "json") {
    std::cout << perf::comparison_json(comparison, base, next).dump(2) << "\n";
  } else {
    std::cout << perf::comparison_text(comparison, base, next);
  }
  return comparison.has_regression() ? 1 : 0;
}

void add_compare(CLI::App& perf) {
  auto c = std::make_shared<CompareCli>();
  auto* cmd = perf.add_subcommand(
      "compare",
      "Compare two records benchmark by benchmark: median ratio NEW/BASE, two-sided Mann-Whitney "
      "U test over the repetitions, and a verdict: slower or faster when the ratio is beyond the "
      "noise threshold AND p < alpha, else unchanged. Exit status 1 when a benchmark (not a "
      "control) is slower.");
  cmd->add_option("BASE", c->base,
                  "Base record: a history index (0 = oldest, -1 = newest, -2 = the one before) or "
                  "a record file")
      ->capture_default_str();
  cmd->add_option("NEW", c->next, "New record: index or file, as BASE")->capture_default_str();
  cmd->add_option("--history", c->history, "History folder, for indices")->capture_default_str();
  cmd->add_option("--threshold", c->threshold,
                  "Noise threshold on the median ratio, a fraction in [0, 1)")
      ->capture_default_str();
  cmd->add_option("--alpha", c->alpha, "Significance level of the U test, in (0, 1)")
      ->capture_default_str();
  cmd->add_option("--metric", c->metric, "cpu_time or real_time (per iteration)")
      ->capture_default_str();
  cmd->add_flag("--normalised", c->normalised,
                "Divide each record's samples by its control time (bench_control) first");
  cmd->add_option("--format", c->format, "text or json")->capture_default_str();
  cmd->callback([c] {
    try {
      set_exit_status(run_compare(*c));
    } catch (const std::exception& e) {
      std::cerr << "shockbench perf compare: " << e.what() << "\n";
      set_exit_status(2);
    }
  });
}

struct DashboardCli {
  std::string history = default_history_dir();
  std::string out = default_dashboard_dir();
  std::string targets = default_targets_file();
  double threshold = 0.05, alpha = 0.05;
  std::string metric = "cpu_time";
  bool no_plots = false;
};

void print_targets(const nlohmann::json& summary) {
  for (const auto& t : summary["targets"]) {
    const auto& latest = t["latest"];
    std::cout << "target " << t["label"].get<std::string>() << ": ";
    const std::string unit = t["unit"].get<std::string>();
    char bound_text[64];
    std::snprintf(bound_text, sizeof bound_text, "%g", t["bound"].get<double>());
    const std::string bound =
        (t["kind"] == "max" ? "<= " : ">= ") + std::string(bound_text) + " " + unit;
    if (latest.is_null()) {
      std::cout << "no data (" << bound << ")\n";
      continue;
    }
    char value[64];
    std::snprintf(value, sizeof value, "%.3g", latest["value"].get<double>());
    std::cout << value << " " << unit << " (" << bound << ") "
              << (latest["met"].get<bool>() ? "met" : "MISSED") << "\n";
  }
}

int run_dashboard(const DashboardCli& d) {
  perf::CompareOptions options;
  options.threshold = d.threshold;
  options.alpha = d.alpha;
  options.metric = perf::parse_metric(d.metric);
  options.validate();
  const auto history = perf::read_perf_history(d.history);
  perf::report_skipped(history, std::cerr);
  const auto targets = perf::read_perf_targets(d.targets);
  auto summary = perf::dashboard_summary(history, targets, options);
  summary["history"] = d.history;
  const fs::path out = d.out;
  const fs::path summary_file = out / "perf_summary.json";
  shockbench::solver::write_file_atomically(summary_file, summary.dump(1) + "\n");
  std::size_t raw = 0, normalised = 0;
  for (const auto& r : summary["regressions"])
    (r["normalised"].get<bool>() ? normalised : raw) += 1;
  std::cout << history.records.size() << " record(s), " << summary["benchmarks"].size()
            << " benchmark(s); regressions marked: " << raw << " raw, " << normalised
            << " normalised\n";
  print_targets(summary);
  std::cout << "wrote " << summary_file.string() << "\n";
  if (d.no_plots) return 0;
  const std::string python = python_interpreter();
  const auto r =
      run_reports_module({"dashboard", "--summary", summary_file.string(), "--out", out.string()});
  if (r.status != 0) {
    std::cerr << "shockbench perf dashboard: the dashboard script failed (" << python
              << " -m shockbench_reports dashboard, status " << r.status
              << "; SHOCKBENCH_PYTHON and SHOCKBENCH_REPORTS choose the interpreter and the "
                 "scripts)\n";
    return 1;
  }
  std::cout << "wrote " << (out / "index.html").string() << "\n";
  return 0;
}

void add_dashboard(CLI::App& perf) {
  auto d = std::make_shared<DashboardCli>();
  auto* cmd = perf.add_subcommand(
      "dashboard",
      "Write an HTML dashboard of the history: per benchmark family a time series over commits "
      "(median with interquartile band, raw and control-normalised), regressions marked, targets "
      "as lines, the latest figures in a table. Plots are drawn by SHOCKBENCH_PYTHON "
      "(default " SHOCKBENCH_DEFAULT_PYTHON
      ") with the scripts in SHOCKBENCH_REPORTS (default the source "
      "tree's reports/).");
  cmd->add_option("--history", d->history, "History folder")->capture_default_str();
  cmd->add_option("--out", d->out, "Output folder (index.html, PNGs, perf_summary.json)")
      ->capture_default_str();
  cmd->add_option("--targets", d->targets, "Targets file (YAML)")->capture_default_str();
  cmd->add_option("--threshold", d->threshold, "Noise threshold of the verdicts, in [0, 1)")
      ->capture_default_str();
  cmd->add_option("--alpha", d->alpha, "Significance level of the verdicts, in (0, 1)")
      ->capture_default_str();
  cmd->add_option("--metric", d->metric, "cpu_time or real_time")->capture_default_str();
  cmd->add_flag("--no-plots", d->no_plots, "Write perf_summary.json only, without Python");
  cmd->callback([d] {
    try {
      set_exit_status(run_dashboard(*d));
    } catch (const std::invalid_argument& e) {
      std::cerr << "shockbench perf dashboard: " << e.what() << "\n";
      set_exit_status(2);
    } catch (const std::exception& e) {
      std::cerr << "shockbench perf dashboard: " << e.what() << "\n";
      set_exit_status(2);
    }
  });
}

}  // namespace

void add_perf_command(CLI::App& app) {
  auto* perf = app.add_subcommand(
      "perf", "Performance: record benchmark runs, compare two records, draw the dashboard");
  perf->require_subcommand(1);
  add_perf_record(*perf);
  add_compare(*perf);
  add_dashboard(*perf);
}

}  // namespace shockbench::app
