// `shockbench verify` and `shockbench compare`: a matrix of runs (suite_plan.hpp), each in its
// own process (suite_runner.hpp), judged by the gates, fitted for convergence, written to
// results.json and drawn into the HTML report (reports/).

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "perf_paths.hpp"
#include <unistd.h>

#include <shockbench/perf/machine_context.hpp>
#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/gates/golden.hpp>
#include <shockbench/verification/suite/suite_results.hpp>
#include <shockbench/verification/suite/suite_runner.hpp>
#include <shockbench/verification/suite/variant_comparison.hpp>

namespace shockbench::app {
namespace {

namespace sv = shockbench::verification;
namespace perf = shockbench::perf;
namespace fs = std::filesystem;

struct SuiteOptions {
  std::string suite = "quick", cases, variants, out, gates;
  int jobs = 0, threads = 0, ranks_per_run = 1;
  bool resume = false, no_report = false, all_snapshots = false, quiet = false;
  bool update_golden = false;
  std::string golden;
};

// A comma list of names; an empty item ("a,,b", a trailing comma) is a typing mistake, refused
// rather than silently dropped.
std::vector<std::string> split_list(const std::string& text, const std::string& option) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (item.empty()) {
      throw sv::ParameterError(option + ": '" + text + "' has an empty item (a comma list: a,b,c)");
    }
    out.push_back(item);
  }
  if (!text.empty() && text.back() == ',') {
    throw sv::ParameterError(option + ": '" + text + "' ends with a comma (a comma list: a,b,c)");
  }
  return out;
}

std::string duration_text(double s) {
  char b[32];
  if (s < 60) {
    std::snprintf(b, sizeof b, "%.1f s", s);
  } else {
    std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
  }
  return b;
}

void print_event(const sv::RunEvent& e) {
  const auto& o = *e.outcome;
  std::string status = e.reused ? "kept" : (o.ok ? "ok" : "FAILED");
  char line[512];
  // Under MPI a rank counts its own runs: "rank 1 [  3]"; a serial suite counts "[  3/45]".
  char count[48];
  if (e.rank >= 0) {
    std::snprintf(count, sizeof count, "rank %d [%3zu]", e.rank, e.done);
  } else {
    std::snprintf(count, sizeof count, "[%3zu/%zu]", e.done, e.total);
  }
  std::snprintf(line, sizeof line, "%s %-36s %-6s %8s   elapsed %s%s%s\n", count,
                e.run->folder.c_str(), status.c_str(),
                duration_text(o.run.value("wall_s", 0.0)).c_str(),
                duration_text(e.elapsed_s).c_str(), e.eta_s > 0 ? ", left ~" : "",
                e.eta_s > 0 ? duration_text(e.eta_s).c_str() : "");
  std::cerr << line;
  if (!o.ok) std::cerr << "          " << o.error << "\n";
}

std::string read_gates_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw sv::ParameterError("--gates " + path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Draws the report with the reports package; false (and a line on stderr) if it could not.
bool draw_report(const fs::path& out) {
  const std::string python = python_interpreter();
  const auto r = run_reports_module({"report", out.string()});
  if (r.status != 0) {
    std::cerr << "shockbench: the report could not be drawn (" << python
              << " -m shockbench_reports report " << out.string() << " ended with status "
              << r.status << "); results.json is complete\n";
    return false;
  }
  return true;
}

// `verify --update-golden`: makes the golden runs (one thread each) and rewrites their stored
// figures, listing what changed.
int update_golden(const SuiteOptions& o) {
  const fs::path dir =
      o.golden.empty() ? source_dir() / "verification" / "golden" : fs::path(o.golden);
  const sv::CaseLibrary library = sv::CaseLibrary::embedded();
  const fs::path scratch =
      fs::temp_directory_path() / ("shockbench-golden-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int status = 0;
  for (const auto& request : sv::golden_requests()) {
    sv::RunOptions ro;
    ro.out_root = scratch;
    ro.quiet = true;
    ro.threads = 1;
    ro.snapshots = false;
    const sv::RunOutcome outcome = sv::run_case(library, request, ro);
    const nlohmann::json now = sv::golden_values(request, outcome);
    const fs::path file = sv::golden_file(dir, request);
    std::size_t changed = 0;
    bool is_new = true;
    if (std::ifstream in{file}) {
      is_new = false;
      try {
        changed = sv::compare_golden(nlohmann::json::parse(in), now).size();
      } catch (const std::exception&) {
        changed = 1;
      }
    }
    if (!outcome.ok) status = 1;
    shockbench::solver::write_file_atomically(file, now.dump(1) + "\n");
    std::printf("%-40s %s\n", file.filename().string().c_str(),
                !outcome.ok ? ("FAILED: " + outcome.error).c_str()
                : is_new    ? "new"
                : changed   ? (std::to_string(changed) + " values changed").c_str()
                            : "unchanged");
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  std::printf("golden values in %s\n", dir.string().c_str());
  return status;
}

// The whole command on this rank; returns the exit status (rank 0's is the command's).
int run_suite_on_rank(const SuiteOptions& o, bool compare) {
  const auto start = std::chrono::steady_clock::now();
  const solver::Communicator& world = solver::Communicator::world();
  // Every rank reads the same input and plans the same suite; rank 0 alone speaks and writes.
  const bool speaks = world.root();
  sv::SuiteSelection selection;
  sv::CaseLibrary library = sv::CaseLibrary::embedded();
  std::optional<fs::path> case_dir;
  try {
    selection.kind = sv::parse_suite_kind(o.suite);
    if (!o.cases.empty()) {
      if (fs::is_directory(o.cases)) {
        library = sv::CaseLibrary::from_directory(o.cases);
        case_dir = fs::absolute(o.cases);
      } else {
        selection.cases = split_list(o.cases, "--cases");
      }
    }
    selection.variants = split_list(o.variants, "--variants");
    if (compare && selection.variants.size() < 2) {
      throw sv::ParameterError(
          "--variants: compare needs at least two variants, e.g. "
          "--variants standard,monaghan92");
    }
    if (o.jobs < 0) throw sv::ParameterError("--jobs: must be >= 1");
    if (o.ranks_per_run > 1 && !world.parallel())
      throw sv::ParameterError("--ranks-per-run " + std::to_string(o.ranks_per_run)
                               + ": needs mpirun (this is one rank; allowed without it: 1)");
    if (o.ranks_per_run > 1 && world.size() % o.ranks_per_run != 0)
      throw sv::ParameterError("--ranks-per-run " + std::to_string(o.ranks_per_run)
                               + ": must divide the " + std::to_string(world.size())
                               + " ranks mpirun started (allowed: a divisor of the rank count)");
    if (o.ranks_per_run > 1 && o.jobs > 1)
      throw sv::ParameterError("--jobs " + std::to_string(o.jobs) + ": with --ranks-per-run "
                               + std::to_string(o.ranks_per_run)
                               + " a group makes one run at a time (allowed: 1)");
    if (o.threads < 0) throw sv::ParameterError("--threads: must be >= 1");
  } catch (const std::invalid_argument& e) {
    if (speaks)
      std::cerr << "shockbench " << (compare ? "compare" : "verify") << ": " << e.what() << "\n";
    return 2;
  }

  sv::SuitePlan plan;
  try {
    // The gates: --gates FILE, else the gates.yaml of a --cases folder, else the built-in ones.
    std::string gates_file = o.gates;
    if (gates_file.empty() && case_dir && fs::exists(*case_dir / "gates.yaml")) {
      gates_file = (*case_dir / "gates.yaml").string();
    }
    const auto gates = gates_file.empty()
                           ? sv::embedded_gates()
                           : sv::parse_gates(read_gates_file(gates_file), gates_file);
    plan = sv::plan_suite(library, selection, gates);
    // Every run's configuration is resolved before anything runs or is written: a bad key in a
    // case file stops the suite here, with its file and key, not after an hour.
    sv::estimate_costs(library, plan);
    if (speaks) require_writable_folder(o.out.empty() ? fs::path("out") : fs::path(o.out), "--out");
    // The folder is rank 0's to make; the others wait for its verdict on it.
    if (world.parallel() && world.broadcast(speaks ? "ok" : "", 0) != "ok")
      throw sv::ParameterError("--out: not writable (see rank 0)");
  } catch (const std::invalid_argument& e) {
    if (speaks)
      std::cerr << "shockbench " << (compare ? "compare" : "verify") << ": " << e.what() << "\n";
    return 2;
  }
  const std::string name = compare ? "compare" : sv::to_string(selection.kind);
  const fs::path out = o.out.empty() ? fs::path("out") / name : fs::path(o.out);

  sv::SuiteRunOptions ro;
  ro.out = out;
  ro.program = executable_path();
  ro.case_dir = case_dir;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  if (world.parallel()) {
    // A rank runs one run at a time with its share of its machine's cores.
    ro.comm = &world;
    ro.ranks_per_run = o.ranks_per_run;
    ro.jobs = o.jobs > 0 ? o.jobs : 1;
    ro.threads = o.threads > 0 ? o.threads : std::max(1, cores / world.ranks_on_node());
  } else {
    ro.jobs = o.jobs > 0 ? o.jobs : cores;
    ro.threads = o.threads;
  }
  ro.resume = o.resume;
  ro.snapshots = o.all_snapshots;
  if (!o.quiet && speaks) {
    if (world.parallel()) {
      std::fprintf(stderr, "%s suite: %zu runs, %zu gates, over %d ranks (%s); results in %s\n",
                   name.c_str(), plan.runs.size(), plan.gates.size(), world.size(),
                   o.ranks_per_run > 1
                       ? ("each run decomposed over " + std::to_string(o.ranks_per_run)).c_str()
                       : (std::to_string(ro.jobs) + " at a time each").c_str(),
                   out.string().c_str());
    } else {
      std::fprintf(stderr, "%s suite: %zu runs, %zu gates, %d at a time; results in %s\n",
                   name.c_str(), plan.runs.size(), plan.gates.size(), ro.jobs,
                   out.string().c_str());
    }
  }
  sv::SuiteHeader header;
  header.suite = name;
  header.started = perf::utc_now_iso8601();
  const auto outcomes = sv::run_suite(library, plan, ro, [&](const sv::RunEvent& e) {
    if (!o.quiet) print_event(e);
  });
  if (!speaks) return 0;

  const auto gates = sv::judge_gates(plan, outcomes);
  const auto fits = sv::fit_suite(plan, outcomes);
  header.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  header.variants = selection.variants.empty() ? (selection.kind == sv::SuiteKind::quick
                                                      ? std::vector<std::string>{"standard"}
                                                      : library.variant_names())
                                               : selection.variants;
  nlohmann::json results = sv::results_json(header, plan, outcomes, gates, fits);
  std::string table;
  if (compare) {
    const auto comparison = sv::compare_variants(plan, outcomes, fits);
    results["comparison"] = sv::comparison_json(comparison);
    table += sv::comparison_table(comparison) + "\n";
  }
  table += sv::gate_table(gates, plan, outcomes);
  shockbench::solver::write_file_atomically(out / "results.json", results.dump(1) + "\n");
  std::fputs(table.c_str(), stdout);
  std::printf("results: %s\n", (out / "results.json").string().c_str());

  bool report_ok = true;
  if (!o.no_report) {
    report_ok = draw_report(out);
    if (report_ok) std::printf("report:  %s\n", (out / "report" / "index.html").string().c_str());
  }
  const bool all_passed = results["totals"]["gates_passed"] == results["totals"]["gates"]
                          && results["totals"]["runs_ok"] == results["totals"]["runs"];
  std::printf("total wall time %s\n", duration_text(header.wall_s).c_str());
  return all_passed && report_ok ? 0 : 1;
}

// Every rank ends with rank 0's status, so that the launcher's status is the command's.
int run_suite_command(const SuiteOptions& o, bool compare) {
  const solver::Communicator& world = solver::Communicator::world();
  int status = 1;
  std::string failure;
  try {
    status = run_suite_on_rank(o, compare);
  } catch (const std::exception& e) {
    if (!world.parallel()) throw;
    failure = e.what();  // this rank's; rank 0's failure is the one reported
  }
  if (!world.parallel()) return status;
  const std::string mine = failure.empty() ? std::to_string(status) : "failure:" + failure;
  const std::string verdict = world.broadcast(mine, 0);
  if (verdict.rfind("failure:", 0) == 0) {
    if (world.root()) std::cerr << "shockbench: " << verdict.substr(8) << "\n";
    return 1;
  }
  return std::stoi(verdict);
}

void add_common_options(CLI::App* cmd, SuiteOptions& o) {
  cmd->add_option("--suite", o.suite,
                  "quick (each case over its quick ladder: minutes) or full (every resolution of "
                  "every ladder: hours)")
      ->capture_default_str();
  cmd->add_option("--cases", o.cases,
                  "A folder of case files to use instead of the built-in ones, or a comma list "
                  "of cases to run, optionally with a dimension: sod,sedov:2");
  cmd->add_option("--gates", o.gates,
                  "A gates file to judge by (default: gates.yaml of the --cases folder if it has "
                  "one, else the built-in gates)");
  cmd->add_option("--out", o.out, "Suite folder (default: out/<suite>)");
  cmd->add_option("--jobs", o.jobs,
                  "Runs at a time, each in its own process (default: the cores); the threads "
                  "are shared out among them")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--threads", o.threads, "Threads in all (default: the cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--ranks-per-run", o.ranks_per_run,
                  "Under mpirun: make each run decomposed over a group of this many ranks "
                  "(a divisor of the rank count; default 1: each rank makes its own runs)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", o.resume,
                "Keep runs already in the suite folder whose configuration hash matches: an "
                "interrupted suite goes on where it stopped");
  cmd->add_flag("--no-report", o.no_report, "Write results.json but no HTML report");
  cmd->add_flag("--all-snapshots", o.all_snapshots,
                "Keep every snapshot of every run (default: only the final one, with the exact "
                "solution)");
  cmd->add_flag("--quiet", o.quiet, "No progress lines");
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  auto* cmd = app.add_subcommand(
      "verify",
      "Run a suite of cases against their exact solutions and judge it by the accuracy gates.\n"
      "Prints a table of the gates (PASS/FAIL), writes OUT/results.json, OUT/runs/ and the HTML\n"
      "report OUT/report/index.html. Exit status 0 when every gate passes and every run\n"
      "finishes, 1 otherwise, 2 on bad input.");
  add_common_options(cmd, *o);
  cmd->add_option("--variants", o->variants,
                  "Comma list of variants (default: standard for quick, all for full)");
  cmd->add_flag("--update-golden", o->update_golden,
                "Instead of a suite: make the golden runs and rewrite the stored values the "
                "regression tests compare against (verification/golden/)");
  cmd->add_option("--golden", o->golden,
                  "Folder of the golden values (default: the source tree's)");
  cmd->callback([o] {
    set_exit_status(o->update_golden ? update_golden(*o) : run_suite_command(*o, false));
  });
}

void add_compare_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Run the same cases with several variants and compare them: per case the error norms and\n"
      "fitted orders per variant, wall time, particles, neighbours per particle, and which\n"
      "variant is best per field. Writes OUT/results.json and the report like verify.");
  add_common_options(cmd, *o);
  cmd->add_option("--variants", o->variants, "Comma list of two or more variants")->required();
  cmd->callback([o] { set_exit_status(run_suite_command(*o, true)); });
}

}  // namespace shockbench::app
