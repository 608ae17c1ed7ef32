// `shockbench judge SNAPSHOT... --case CASE`: any SPH code's snapshots against a case's exact
// solution (judge/judge.hpp), with the error rows, metrics, convergence fits and gates `run` and
// `verify` give; exit status 1 when a gate fails, so another project's ctest can use it.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "perf_paths.hpp"

#include <shockbench/perf/machine_context.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/config/text_input.hpp>
#include <shockbench/verification/judge/judge.hpp>
#include <shockbench/verification/snapshots/snapshot_formats.hpp>

namespace shockbench::app {
namespace {

namespace sv = shockbench::verification;
namespace fs = std::filesystem;

struct JudgeOptions {
  std::vector<std::string> snapshots, set;
  std::string case_name, format = "auto", gates, out = "out/judge", cases, resolution;
  int dim = 0;
  bool report = false;
};

std::vector<double> resolution_labels(const std::string& text) {
  std::vector<double> out;
  if (text.empty()) return out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    double v = 0.0;
    try {
      v = sv::parse_number(item, "--resolution");
    } catch (const std::invalid_argument& e) {
      throw sv::ParameterError(std::string(e.what()) + " (a comma list of numbers > 0)");
    }
    if (!(v > 0)) throw sv::ParameterError("--resolution: " + item + " is not > 0");
    out.push_back(v);
  }
  if (text.back() == ',')
    throw sv::ParameterError("--resolution: '" + text + "' ends with a comma");
  return out;
}

std::vector<sv::Gate> read_gates(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw sv::ParameterError("--gates " + path + ": is a folder");
  std::ifstream in(path);
  if (!in) throw sv::ParameterError("--gates " + path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return sv::parse_gates(text.str(), path);
}

int run_judge(const JudgeOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::string started = perf::utc_now_iso8601();
  sv::JudgeResult result;
  std::vector<sv::Gate> gates;
  try {
    const sv::CaseLibrary library =
        o.cases.empty() ? sv::CaseLibrary::embedded() : sv::CaseLibrary::from_directory(o.cases);
    if (o.dim < 0 || o.dim > 3) throw sv::ParameterError("--dim: must be 1, 2 or 3");
    sv::JudgeRequest request;
    for (const auto& s : o.snapshots) request.snapshots.emplace_back(s);
    request.case_name = o.case_name;
    request.dim = o.dim;
    request.overrides = o.set;
    request.format = sv::parse_snapshot_format(o.format);
    request.resolutions = resolution_labels(o.resolution);
    if (!o.gates.empty()) gates = read_gates(o.gates);
    require_writable_folder(o.out, "--out");
    result = sv::judge_snapshots(library, request, o.gates.empty() ? nullptr : &gates);
  } catch (const std::invalid_argument& e) {  // ParameterError and the exact solvers' checks
    std::cerr << "shockbench judge: " << e.what() << "\n";
    return 2;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sv::write_judgement(result, o.out, started, wall_s, o.report);
  std::fputs(sv::judge_summary(result).c_str(), stdout);
  bool ok = true;
  if (!o.gates.empty()) {
    std::printf("gates of %s:\n", o.gates.c_str());
    std::fputs(sv::gate_table(result.gates, result.plan, result.outcomes).c_str(), stdout);
    for (const auto& g : result.gates) ok = ok && g.result.pass;
  }
  if (o.report) {
    const auto r = run_reports_module({"report", o.out});
    if (r.status != 0) {
      std::cerr << "shockbench judge: the report could not be drawn (" << python_interpreter()
                << " -m shockbench_reports report " << o.out << " ended with status " << r.status
                << "); the results are complete\n";
      ok = false;
    } else {
      std::printf("report: %s\n", (fs::path(o.out) / "report" / "index.html").string().c_str());
    }
  }
  std::printf("results in %s\n", o.out.c_str());
  return ok ? 0 : 1;
}

}  // namespace

void add_judge_command(CLI::App& app) {
  auto o = std::make_shared<JudgeOptions>();
  auto* cmd = app.add_subcommand(
      "judge",
      "Judge any SPH code's snapshots against a case's exact solution: the error norms, metrics,\n"
      "convergence fit and gates `run` and `verify` give. Reads SWIFT snapshots and initial\n"
      "conditions, Phantom HDF5 (phantom2hdf5), ShockBench snapshots and text columns. Writes\n"
      "OUT/errors.csv, errors.json, metrics.json, results.json and OUT/runs/. Exit status 1 when\n"
      "a gate of --gates fails, 2 on bad input.");
  cmd->add_option("snapshots", o->snapshots, "Snapshot files, one case at one or more resolutions");
  cmd->add_option("--case", o->case_name,
                  "The case whose exact solution judges them (sod, sedov, noh)");
  cmd->add_option("--dim", o->dim, "Dimension (default: the snapshots')")->check(CLI::Range(1, 3));
  cmd->add_option("--set", o->set,
                  "Override a case key, Section:key=value (repeatable), e.g. "
                  "--set InitialConditions:x_diaphragm=0.5; Snapshot:time, Snapshot:eta and "
                  "Snapshot:origin tell what a file does not");
  cmd->add_option("--format", o->format, "auto, swift, phantom, shockbench or columns")
      ->capture_default_str();
  cmd->add_option("--gates", o->gates,
                  "A gates file (gates.yaml's format): the gates of the case in the snapshots' "
                  "dimension are judged, resolutions naming snapshots");
  cmd->add_option("--resolution", o->resolution,
                  "The snapshots' resolution labels, a comma list in their order (default: a "
                  "ShockBench snapshot's own, else the particle count)");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--cases", o->cases, "Folder of case files to use instead of the built-in ones");
  cmd->add_flag("--report", o->report,
                "Draw the report (profiles against the exact solution, convergence, maps) into "
                "OUT/report/index.html");
  cmd->callback([o] { set_exit_status(run_judge(*o)); });
}

}  // namespace shockbench::app
