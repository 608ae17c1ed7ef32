// `shockbench run CASE`: one case at one resolution with one variant, judged against its exact
// solution; writes the run folder (docs/output-files.md) and prints a one-screen summary.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"

#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/run/case_run.hpp>

namespace shockbench::app {
namespace {

// A run reads one resolution, but a bad rung in the case's ladders is a mistake in the file all
// the same: refused here, not first by a suite hours later.
void check_ladders(const verification::CaseLibrary& library,
                   const verification::CaseRequest& request) {
  const int dim = verification::resolve_dimension(library, request);
  const verification::ParameterSet p = library.case_parameters(request.case_name);
  for (const std::string kind : {"ladder", "quick"}) {
    const std::string key = kind + "_" + std::to_string(dim) + "d";
    if (p.has("Resolution", key)) {
      (void)verification::resolution_ladder(library, request.case_name, dim, kind);
    }
  }
}

}  // namespace

namespace sv = shockbench::verification;

namespace {

// The Scheme's field table (scheme_fields()), one key a line, with the defaults of Scheme{}.
void print_scheme_fields() {
  const auto defaults = solver::parameters(solver::Scheme{});
  const auto default_of = [&](const std::string& key) {
    for (const auto& [k, v] : defaults) {
      if (k == key) return v;
    }
    return std::string();
  };
  std::printf("Scheme keys (--set Scheme:key=value, or a case file's Scheme section):\n");
  for (const auto& f : solver::scheme_fields()) {
    std::printf("  %-17s %s (default %s; allowed: %s)\n", f.key.c_str(), f.description.c_str(),
                default_of(f.key).c_str(), f.allowed.c_str());
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Options {
    std::string case_name, variant = "standard", out = "out", cases;
    int dim = 0, threads = 0;
    double resolution = 0.0;
    std::vector<std::string> set;
    bool quiet = false, no_snapshots = false, list = false, help_scheme = false, restart = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run one case (sod, sedov, noh, wedge, windtunnel-step) at one resolution with one variant, "
      "against its exact "
      "solution.\nWrites OUT/<case>-<dim>d-<variant>-n<resolution>/ (snapshots, errors, "
      "conservation, run.json)\nand prints the error norms and conservation errors.");
  cmd->add_option("case", o->case_name, "Case name (see --list)");
  cmd->add_option("--dim", o->dim, "Dimension, 1-3 (default: the case's first)")
      ->check(CLI::Range(1, 3));
  auto* resolution_option =
      cmd->add_option("--resolution", o->resolution,
                      "Particles per unit length on the densest lattice (default: the case's)");
  cmd->add_option("--variant", o->variant, "Method variant (see --list)")->capture_default_str();
  cmd->add_option("--set", o->set,
                  "Override a case or scheme key: Section:key=value (repeatable), e.g. "
                  "--set Scheme:cfl=0.2 --set Case:end_time=0.1");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--cases", o->cases, "Folder of case files to use instead of the built-in ones");
  auto* threads_option = cmd->add_option("--threads", o->threads, "OpenMP threads (default: all)");
  cmd->add_flag("--quiet", o->quiet, "No progress line");
  cmd->add_flag("--no-snapshots", o->no_snapshots,
                "Write only the final snapshot (with the exact solution)");
  cmd->add_flag("--restart", o->restart,
                "Continue an interrupted run (the same command line) from the last complete "
                "snapshot in its folder; the results equal those of an uninterrupted run");
  cmd->add_flag("--list", o->list, "List the cases and variants, then exit");
  cmd->add_flag("--help-scheme", o->help_scheme,
                "List the Scheme keys (--set Scheme:key=value) with their allowed values, "
                "defaults and meaning, then exit");
  cmd->callback([o, resolution_option, threads_option] {
    try {
      const sv::CaseLibrary library = o->cases.empty() ? sv::CaseLibrary::embedded()
                                                       : sv::CaseLibrary::from_directory(o->cases);
      if (o->help_scheme) {
        print_scheme_fields();
        set_exit_status(0);
        return;
      }
      if (o->list) {
        std::printf("cases:");
        for (const auto& c : library.case_names()) std::printf(" %s", c.c_str());
        std::printf("\nvariants:\n");
        for (const auto& v : library.variant_names()) {
          std::printf("  %-16s %s\n", v.c_str(), library.variant_description(v).c_str());
        }
        set_exit_status(0);
        return;
      }
      if (o->case_name.empty()) throw sv::ParameterError("CASE is required (see --list)");
      if (o->dim < 0 || o->dim > 3) throw sv::ParameterError("--dim: must be 1, 2 or 3");
      // Given options are checked as given: 0 is not "the default" when a person typed it.
      if (resolution_option->count() > 0 && !(o->resolution > 0 && std::isfinite(o->resolution))) {
        throw sv::ParameterError("--resolution: " + resolution_option->as<std::string>()
                                 + " is out of range: must be a number > 0");
      }
      if (threads_option->count() > 0 && o->threads < 1) {
        throw sv::ParameterError("--threads: " + std::to_string(o->threads)
                                 + " is out of range: must be >= 1");
      }
      require_writable_folder(o->out, "--out");
      sv::CaseRequest request{o->case_name, o->dim, o->resolution, o->variant, o->set};
      check_ladders(library, request);
      sv::RunOptions options;
      options.out_root = o->out;
      options.quiet = o->quiet;
      options.threads = o->threads;
      options.snapshots = !o->no_snapshots;
      options.restart = o->restart;
      const sv::RunOutcome outcome = sv::run_case(library, request, options);
      if (solver::Communicator::world().root()) {
        std::fputs(outcome.summary.c_str(), stdout);
        std::printf("  results in %s\n", outcome.folder.string().c_str());
      }
      set_exit_status(outcome.ok ? 0 : 1);
    } catch (const std::invalid_argument& e) {  // ParameterError and the solver's own checks
      if (solver::Communicator::world().root()) std::cerr << "shockbench run: " << e.what() << "\n";
      set_exit_status(2);
    }
  });
}

}  // namespace shockbench::app
