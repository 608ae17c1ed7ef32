#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <vector>

#include "run/restart_point.hpp"
#include <omp.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/io/xdmf.hpp>
#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/solver/regularization/regularizer_restart.hpp>
#include <shockbench/solver/stepping/conservation_log.hpp>
#include <shockbench/verification/config/build_info.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/run/case_run.hpp>
#include <shockbench/verification/run/judgement.hpp>
#include <shockbench/verification/run/progress.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

// The ranks of the run this thread is making (RunOptions::comm, else the world).
thread_local const sv::Communicator* run_ranks = nullptr;
const sv::Communicator& ranks() {
  return run_ranks ? *run_ranks : sv::Communicator::world();
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

template <int Dim>
sv::SnapshotMetadata<Dim> metadata(const PreparedCase<Dim>& prepared,
                                   const sv::Simulation<Dim>& sim, std::int64_t next_output) {
  sv::SnapshotMetadata<Dim> m;
  sv::record_run_state(sim, m);
  m.next_output_index = next_output;
  m.box = sim.box_faces().box;
  m.code_version = code_version();
  m.git_commit = git_commit();
  m.build_flags = build_flags();
  const sv::Scheme& s = prepared.settings.scheme;
  m.scheme_name = prepared.settings.variant;
  m.scheme_reference = sv::describe(s);
  m.kernel = std::string(sv::to_string(s.kernel));
  m.eta = s.eta;
  m.cfl = s.cfl;
  for (const auto& [k, v] : sv::parameters(s)) {
    if (k != "reference" && k != "kernel" && k != "eta" && k != "cfl") {
      m.scheme_parameters.emplace_back(k, v);
    }
  }
  m.scheme_parameters.emplace_back("integrator",
                                   std::string(sv::to_string(sim.options().integrator)));
  for (const auto& [k, v] : prepared.parameters.resolved()) m.parameters.emplace_back(k, v);
  return m;
}

std::string snapshot_name(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "snapshot_%04d", index);
  return buffer;
}

template <int Dim>
nlohmann::json totals_json(const sv::ConservedTotals<Dim>& t) {
  std::vector<double> p(t.momentum.data(), t.momentum.data() + Dim);
  return {{"mass", t.mass},
          {"momentum", p},
          {"kinetic", t.kinetic},
          {"thermal", t.thermal},
          {"total", t.total()}};
}

std::string summary_text(const RunOutcome& o, const CaseSettings& s, std::size_t particles) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%s %dD, variant %s, resolution %g: %zu particles, %s\n",
                s.case_name.c_str(), s.dim, s.variant.c_str(), s.resolution, particles,
                o.ok ? "finished" : "FAILED");
  out += line;
  if (!o.ok) return out + "  " + o.error + "\n";
  const auto& run = o.run;
  std::snprintf(line, sizeof line,
                "  t = %g in %lld steps, %.2f s wall, %.1f neighbours/particle\n",
                run["t_end"].get<double>(), run["steps"].get<long long>(),
                run["wall_s"].get<double>(), run["mean_neighbours"].get<double>());
  out += line;
  std::snprintf(line, sizeof line, "  %-5s %-9s %-9s %12s %12s %12s   mask\n", "field", "weighting",
                "profile", "L1", "L2", "Linf");
  out += line;
  for (const auto& r : o.errors) {
    std::snprintf(line, sizeof line, "  %-5s %-9s %-9s %12.4e %12.4e %12.4e   %s\n",
                  r.field.c_str(), r.weighting.c_str(), r.profile.c_str(), r.L1, r.L2, r.Linf,
                  r.mask.c_str());
    out += line;
  }
  const auto& worst = run["conservation"]["worst_relative_error"];
  std::snprintf(line, sizeof line,
                "  conservation (worst over the run, relative): mass %.2e, momentum %.2e, "
                "energy %.2e\n",
                worst["mass"].get<double>(), worst["momentum"].get<double>(),
                worst["energy"].get<double>());
  out += line;
  for (const auto& [k, v] : o.metrics.items()) {
    if (v.is_number()) {
      std::snprintf(line, sizeof line, "  %s = %.6g\n", k.c_str(), v.get<double>());
      out += line;
    }
  }
  return out;
}

// Against the exact solution: the error rows, the problem's metrics, the reference in the last
// snapshot and exact.csv.
template <int Dim>
void judge_exact(const Problem& problem, const ExactSolution& exact, const sv::Simulation<Dim>& sim,
                 const CaseSettings& s, const std::filesystem::path& folder, RunOutcome& outcome,
                 double wall_s) {
  const double t = sim.time();
  // A decomposed run is judged on rank 0 over every rank's particles, in id order.
  const sv::ParticleSet<Dim> all = sim.decomposed() ? sim.gathered() : sv::ParticleSet<Dim>{};
  if (!ranks().root()) return;
  const sv::ParticleSet<Dim>& particles = sim.decomposed() ? all : sim.particles();
  const std::size_t n = sim.decomposed() ? all.size() : sim.n_real();
  ErrorRow base;
  base.case_name = s.case_name;
  base.variant = s.variant;
  base.resolution = s.resolution;
  base.steps = std::size_t(sim.state().step);
  base.wall_s = wall_s;
  Judgement j = judge_particles(problem, exact, particles, n, t, s.metrics, base);
  outcome.errors = std::move(j.errors);
  outcome.metrics = std::move(j.metrics);
  write_reference(j.sampled, exact, t, folder / (snapshot_name(s.snapshots) + ".h5"));
  write_exact_profile(j.sampled, exact, t, s.metrics.profile == ProfileCoordinate::r,
                      folder / "exact.csv");
}

// A problem with an exact solution is judged against it; one without by its own metrics.
template <int Dim>
void judge(const PreparedCase<Dim>& prepared, const std::optional<ExactSolution>& exact,
           const sv::Simulation<Dim>& sim, RunOutcome& outcome, double wall_s) {
  if (exact) {
    judge_exact(*prepared.problem, *exact, sim, prepared.settings, outcome.folder, outcome, wall_s);
  } else {
    outcome.metrics =
        prepared.problem->particle_metrics(prepared, sim.particles(), sim.n_real(), outcome.folder);
  }
}

// run.json's description of the run before it starts: the case, the build, the scheme and every
// parameter.
template <int Dim>
nlohmann::json run_description(const PreparedCase<Dim>& prepared, std::size_t particles) {
  const CaseSettings& s = prepared.settings;
  nlohmann::json run = {{"case", s.case_name},
                        {"problem", s.problem},
                        {"description", s.description},
                        {"dim", Dim},
                        {"variant", s.variant},
                        {"variant_description", s.variant_description},
                        {"resolution", s.resolution},
                        {"particles", particles},
                        {"t_end", s.end_time},
                        {"git_commit", git_commit()},
                        {"build_flags", build_flags()},
                        {"machine", machine_description()},
                        {"threads", omp_get_max_threads()},
                        {"configuration_hash", prepared.parameters.hash()}};
  nlohmann::json scheme = nlohmann::json::object();
  for (const auto& [k, v] : sv::parameters(s.scheme)) scheme[k] = v;
  scheme["integrator"] = std::string(sv::to_string(s.options.integrator));
  run["scheme"] = scheme;
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& [k, v] : prepared.parameters.resolved()) parameters[k] = v;
  run["parameters"] = parameters;
  return run;
}

// No regularization lattice node inside a body (the inflow buffer lies outside the box, whose
// lattice the regularization fills).
template <int Dim>
sv::BodyPredicate<Dim> inside_bodies(const sv::BoundarySpec<Dim>& boundary) {
  sv::BodyPredicate<Dim> inside;
  if constexpr (Dim == 2) {
    if (!boundary.bodies.empty()) {
      inside = [outlines = std::vector<sv::BodyOutline>(
                    boundary.bodies.begin(), boundary.bodies.end())](const sv::Vec<2>& x) {
        return sv::inside_any(std::span<const sv::BodyOutline>(outlines), x);
      };
    }
  }
  return inside;
}

// The box the regularization lattice fills. Past the exit the stream is aimed at (the outflow
// face across the inflow's axis) the lattice reaches 3 coarse spacings beyond the deletion
// plane, so that mass flowing out can land beyond it and be removed at the next transfer. A
// lattice ending at the plane would scatter it back in (the scatter spreads each particle over
// about two cells) and pile the flow up. The other exits (a mostly tangential stream) keep the
// box: extended, the scatter would bleed the tangential stream's mass out through them. Upper
// faces only: nodes are laid from box.lo, which must not move.
template <int Dim>
sv::BoxFaces<Dim> regularization_domain(const PreparedCase<Dim>& prepared,
                                        const sv::Simulation<Dim>& sim) {
  sv::BoxFaces<Dim> domain = sim.box_faces();
  if (prepared.boundary.inflow) {
    const auto& plan = *prepared.regularization;
    const double coarse = plan.levels.h0 / plan.levels.eta;
    for (const auto& o : prepared.boundary.outflows) {
      if (o.side == 1 && o.axis == prepared.boundary.inflow->axis) {
        domain.box.hi[o.axis] += 3.0 * coarse;
      }
    }
  }
  return domain;
}

// Regularized SPH: the initial state onto the lattice at the start, then the trigger after
// every step.
template <int Dim>
struct Regularization {
  std::optional<sv::Regularizer<Dim>> regularizer;
  sv::ConservationErrors<Dim> start_change;
};

template <int Dim>
void start_regularization(const PreparedCase<Dim>& prepared, sv::Simulation<Dim>& sim,
                          Regularization<Dim>& r) {
  if (!prepared.regularization) return;
  r.regularizer.emplace(*prepared.regularization, regularization_domain(prepared, sim),
                        inside_bodies(prepared.boundary));
  r.start_change = r.regularizer->start(sim);
}

// A restart: the regularizer as the interrupted run left it (no start transfer).
template <int Dim>
void resume_regularization(const PreparedCase<Dim>& prepared, sv::Simulation<Dim>& sim,
                           const RestartPoint<Dim>& from, Regularization<Dim>& r) {
  if (!prepared.regularization) return;
  if (from.regularizer == nullptr)
    throw ParameterError("--restart: " + from.file.string()
                         + " has no /Regularizer group, but this configuration regularizes");
  r.regularizer.emplace(*prepared.regularization, regularization_domain(prepared, sim),
                        inside_bodies(prepared.boundary));
  sv::restore_regularizer(*r.regularizer, *from.regularizer);
  r.start_change = from.record.regularization_start;
}

// Integrates to the end time: the conservation log at every step, a progress line, the
// snapshots (the last one always) and their XDMF series. Returns the particle steps taken.
// Every snapshot is a restart file: beside the particles and the integrator state it carries
// the run's record and the regularizer's state. A restart starts after snapshot `from->index`
// with the log rows and series the interrupted run had written up to it.
template <int Dim>
double step_to_end(const PreparedCase<Dim>& prepared, sv::Simulation<Dim>& sim,
                   Regularization<Dim>& regularization, const std::filesystem::path& folder,
                   const RunOptions& options, const RestartPoint<Dim>* from) {
  const CaseSettings& s = prepared.settings;
  RunRecord<Dim> record;
  record.configuration_hash = prepared.parameters.hash();
  record.log_initial = sim.initial_totals();
  record.regularization_start = regularization.start_change;
  std::vector<sv::XdmfEntry> series;
  int first = 1;
  if (from != nullptr) {
    record = from->record;
    series = from->series;
    first = from->index + 1;
    // A kill between a snapshot and its .xmf leaves the .xmf out: they are written again.
    for (const auto& e : series) {
      if (!ranks().root()) break;
      const std::string stem = e.h5_file.substr(0, e.h5_file.size() - 3);
      sv::write_xdmf_snapshot(folder / (stem + ".xmf"), e.h5_file, e.n, Dim, e.time);
    }
  }
  // Decomposed over ranks, the ranks write each snapshot together and rank 0 every other file;
  // the others only take part in the collective steps (totals, snapshots).
  const bool writer = ranks().root();
  std::optional<sv::ConservationLog<Dim>> log;
  if (writer) {
    log.emplace(folder / "conservation.csv", record.log_initial,
                from != nullptr ? std::string_view(from->log_rows) : "");
    if (from == nullptr) log->record(0, 0.0, 0.0, sim.initial_totals());
  }
  auto write = [&](int index) {
    const std::string name = snapshot_name(index);
    sv::SnapshotMetadata<Dim> m = metadata(prepared, sim, index + 1);
    m.extra_groups.push_back(run_record_group(record));
    if (regularization.regularizer)
      m.extra_groups.push_back(sv::regularizer_group(*regularization.regularizer));
    std::size_t n = sim.n_real();
    if (sim.decomposed() && sv::collective_snapshots()) {
      const sv::IdBlock<Dim> block = sim.id_block();
      n = block.total;
      sv::write_snapshot_together<Dim>(folder / (name + ".h5"), block, m,
                                       sim.decomposition()->comm());
      if (!writer) return;
    } else {
      // Without parallel HDF5 a decomposed run's snapshot goes through rank 0.
      const sv::ParticleSet<Dim> all = sim.decomposed() ? sim.gathered() : sv::ParticleSet<Dim>{};
      if (!writer) return;
      const sv::ParticleSet<Dim>& out = sim.decomposed() ? all : sim.particles();
      n = sim.decomposed() ? all.size() : sim.n_real();
      sv::write_snapshot<Dim>(folder / (name + ".h5"), out, n, m, sim.departed());
    }
    sv::write_xdmf_snapshot(folder / (name + ".xmf"), name + ".h5", n, Dim, sim.time());
    series.push_back({name + ".h5", n, sim.time()});
  };
  if (from == nullptr && options.snapshots) write(0);
  ProgressLine progress(s.case_name + " " + std::to_string(Dim) + "D n=" + number(s.resolution),
                        s.end_time, options.quiet || !writer);
  for (int k = first; k <= s.snapshots; ++k) {
    const double t_out = k == s.snapshots ? s.end_time : s.end_time * k / s.snapshots;
    while (sim.time() < t_out) {
      const sv::StepReport r = sim.step(t_out);
      if (regularization.regularizer) regularization.regularizer->after_step(sim);
      const sv::ConservedTotals<Dim> totals = sim.totals();
      const std::size_t particles = sim.n_global();
      if (log) log->record(r.step, r.time, r.dt, totals);
      record.particle_steps +=
          sim.options().individual_steps ? double(r.active) : double(particles);
      progress.update(std::size_t(r.step), r.time, r.dt, particles);
    }
    if (options.snapshots || k == s.snapshots) write(k);
    sim.sync_point();
  }
  progress.finish();
  if (!writer) return record.particle_steps;
  log->close();
  sv::write_xdmf_series(folder / "snapshots.xmf", series, Dim);
  return record.particle_steps;
}

// run.json's conservation record: the totals at the start and the end, the worst errors.
template <int Dim>
nlohmann::json conservation_record(const sv::Simulation<Dim>& sim) {
  const auto worst = sim.worst_errors();
  double worst_momentum = 0.0;
  for (int k = 0; k < Dim; ++k) worst_momentum = std::max(worst_momentum, worst.momentum[k]);
  return {{"initial", totals_json(sim.initial_totals())},
          {"final", totals_json(sim.totals())},
          {"worst_relative_error",
           {{"mass", worst.mass}, {"momentum", worst_momentum}, {"energy", worst.energy}}}};
}

// run.json's regularization record: how often and why it fired, and what it changed.
template <int Dim>
nlohmann::json regularization_record(const Regularization<Dim>& r, const sv::Simulation<Dim>& sim) {
  const auto& g = r.regularizer->summary();
  const auto drift = sim.remap_drift();
  double worst_p = 0.0, sum_p = 0.0;
  for (int k = 0; k < Dim; ++k) {
    worst_p = std::max(worst_p, g.worst_drift.momentum[k]);
    sum_p = std::max(sum_p, drift.momentum[k]);
  }
  return {{"count", g.count},
          {"by_interval", g.by_interval},
          {"by_displacement", g.by_displacement},
          {"by_unity_error", g.by_unity_error},
          {"worst_relative_drift",
           {{"mass", g.worst_drift.mass}, {"momentum", worst_p}, {"energy", g.worst_drift.energy}}},
          {"summed_relative_drift",
           {{"mass", drift.mass}, {"momentum", sum_p}, {"energy", drift.energy}}},
          {"nearest_node_fallbacks", g.nearest_node_fallbacks},
          {"positive_kernel_fallbacks", g.positive_kernel_fallbacks},
          {"start", std::string(sv::to_string(r.regularizer->plan().start))},
          {"start_relative_change",
           {{"mass", r.start_change.mass},
            {"momentum", r.start_change.momentum.norm()},
            {"energy", r.start_change.energy}}},
          {"levels", r.regularizer->plan().levels.max_level},
          {"finest_level_present", r.regularizer->grid().max_level()}};
}

// run.json's records of a finished run: conservation, regularization, steps, open boundaries
// and neighbour lists.
template <int Dim>
void record_finished_run(const sv::Simulation<Dim>& sim, const Regularization<Dim>& regularization,
                         double particle_steps, nlohmann::json& run) {
  run["conservation"] = conservation_record(sim);
  if (regularization.regularizer)
    run["regularization"] = regularization_record(regularization, sim);
  run["steps"] = sim.state().step;
  run["particle_steps"] = particle_steps;
  run["final_particles"] = sim.n_global();
  if (sim.boundary_spec().open()) {
    const auto f = sim.net_flux();
    run["open_boundaries"] = {{"joined", sim.particles_joined()},
                              {"removed", sim.particles_removed()},
                              {"net_mass_flux", f.mass},
                              {"boundary_work", sim.state().boundary_work},
                              {"corner_fix_energy", sim.corner_fix_energy()}};
  }
  run["neighbour_rebuilds"] = sim.neighbour_rebuilds();
  run["mean_neighbours"] = sim.mean_neighbours();
  run["ranks"] = ranks().size();
  if (const auto* d = sim.decomposition()) {
    const double mine[3] = {double(sim.n_real()), double(d->halo_size()),
                            double(d->comm().bytes_sent())};
    const auto all = d->comm().all_gather(mine);
    std::vector<double> owned, halo;
    double bytes = 0.0;
    for (const auto& r : all) {
      owned.push_back(r[0]);
      halo.push_back(r[1]);
      bytes += r[2];
    }
    const double steps = std::max<double>(1.0, double(sim.state().step));
    run["decomposition"] = {{"curve", "morton"},
                            {"particles", owned},
                            {"halo", halo},
                            {"imbalance", d->stats().imbalance},
                            {"rebalances", d->comm().sum(std::int64_t(d->stats().rebalances))},
                            {"migrated", d->comm().sum(std::int64_t(d->stats().migrations))},
                            {"bytes_sent_per_step", bytes / steps}};
  }
}

// The run decomposed over the world's ranks when there are several.
sv::SimulationOptions simulation_options(const CaseSettings& s) {
  sv::SimulationOptions o = s.options;
  if (ranks().parallel()) o.comm = &ranks();
  return o;
}

class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Sets up the simulation, integrates it and judges it; a failed run throws std::runtime_error.
template <int Dim>
void simulate(PreparedCase<Dim>& prepared, const std::optional<ExactSolution>& exact,
              const RunOptions& options, const Stopwatch& clock, RunOutcome& outcome) {
  const CaseSettings& s = prepared.settings;
  sv::Simulation<Dim> sim(std::move(prepared.initial.particles), prepared.boundary, s.scheme,
                          simulation_options(s));
  Regularization<Dim> regularization;
  start_regularization(prepared, sim, regularization);
  const double particle_steps =
      step_to_end<Dim>(prepared, sim, regularization, outcome.folder, options, nullptr);
  judge(prepared, exact, sim, outcome, clock.seconds());
  record_finished_run(sim, regularization, particle_steps, outcome.run);
  outcome.run["status"] = "ok";
  outcome.ok = true;
}

// The same from a restart point: the Simulation, its tallies, the departed particles and the
// regularizer as the snapshot holds them.
template <int Dim>
void simulate_from(PreparedCase<Dim>& prepared, const std::optional<ExactSolution>& exact,
                   RestartPoint<Dim>& from, const RunOptions& options, const Stopwatch& clock,
                   RunOutcome& outcome) {
  const CaseSettings& s = prepared.settings;
  sv::Simulation<Dim> sim(std::move(from.snapshot.particles), prepared.boundary, s.scheme,
                          simulation_options(s), from.state.state, from.state.initial);
  sim.restore_tallies(from.state.tallies);
  if (s.options.individual_steps) {
    if (from.state.signal_velocities.size() != sim.n_real())
      throw ParameterError("--restart: " + from.file.string() + " holds no signal velocities for "
                           "its particles (group /TimeSteps), which individual time steps need");
    sim.restore_signal_velocities(std::move(from.state.signal_velocities));
  }
  if (!from.snapshot.departed.empty()) sim.restore_departed(std::move(from.snapshot.departed));
  Regularization<Dim> regularization;
  resume_regularization(prepared, sim, from, regularization);
  const double particle_steps =
      step_to_end(prepared, sim, regularization, outcome.folder, options, &from);
  judge(prepared, exact, sim, outcome, clock.seconds());
  record_finished_run(sim, regularization, particle_steps, outcome.run);
  outcome.run["status"] = "ok";
  outcome.ok = true;
}

// The run's files: errors and metrics of a finished run, run.json always; and the summary.
void write_outcome(RunOutcome& outcome, const CaseSettings& s, std::size_t particles,
                   double wall_s) {
  if (!ranks().root()) return;  // rank 0 writes a decomposed run's files
  nlohmann::json& run = outcome.run;
  run["wall_s"] = wall_s;
  if (run.contains("particle_steps")) {
    run["particle_steps_per_s"] = run["particle_steps"].get<double>() / run["wall_s"].get<double>();
  }
  if (outcome.ok) {
    for (auto& r : outcome.errors) r.wall_s = run["wall_s"];
    write_errors_files(outcome.folder, outcome.errors);
    sv::write_file_atomically(outcome.folder / "metrics.json", outcome.metrics.dump(1) + "\n");
  }
  sv::write_file_atomically(outcome.folder / "run.json", run.dump(1) + "\n");
  outcome.summary = summary_text(outcome, s, particles);
}

template <int Dim>
RunOutcome run_in(const CaseLibrary& library, const CaseRequest& request,
                  const RunOptions& options) {
  PreparedCase<Dim> prepared = prepare_case<Dim>(library, request);  // throws on bad input
  const CaseSettings& s = prepared.settings;
  const std::optional<ExactSolution> exact = prepared.problem->exact_solution(prepared);
  if (options.threads > 0) omp_set_num_threads(options.threads);

  if (ranks().parallel()) {
    std::string what;
    if (prepared.regularization) what = "Regularized SPH (variant " + s.variant + ")";
    if (prepared.boundary.extended()) what = "the open faces and bodies of " + s.case_name;
    if (prepared.boundary.corner_fix.options.enabled) what = "the corner fix";
    if (!what.empty())
      throw NotDecomposedError(what
                               + " is not decomposed over MPI ranks yet: run it on one rank "
                                 "(without mpirun)");
  }
  RunOutcome outcome;
  outcome.folder = options.out_root / run_folder_name(s.case_name, Dim, s.variant, s.resolution);
  std::optional<RestartPoint<Dim>> from;
  if (options.restart) {
    // Not from the final snapshot: the run's record at its end reads neighbour lists that only
    // the steps before it leave behind.
    if (!options.snapshots)
      throw ParameterError(
          "--restart: --no-snapshots writes no snapshot before the last one, "
          "so there is nothing to restart from");

    from = find_restart_point<Dim>(outcome.folder, prepared.parameters.hash(), s.snapshots - 1);
  }
  const bool existed = std::filesystem::exists(outcome.folder);
  const bool root_existed = std::filesystem::exists(options.out_root);
  std::filesystem::create_directories(outcome.folder);
  const std::size_t n = prepared.initial.particles.size();
  outcome.run = run_description(prepared, n);
  if (from) {
    outcome.run["restarted_from"] = {{"snapshot", from->file.filename().string()},
                                     {"step", from->snapshot.metadata.step},
                                     {"time", from->snapshot.metadata.time}};
  }
  const Stopwatch clock;
  try {
    if (from) {
      simulate_from(prepared, exact, *from, options, clock, outcome);
    } else {
      simulate(prepared, exact, options, clock, outcome);
    }
  } catch (const std::invalid_argument& e) {
    // The solver refused the set-up (e.g. smoothing lengths too large for the box): bad input,
    // so the folder this run made goes again and the message names what the user chose.
    std::error_code ec;
    if (!existed) std::filesystem::remove_all(outcome.folder, ec);
    if (!root_existed) std::filesystem::remove_all(options.out_root, ec);
    if (dynamic_cast<const ParameterError*>(&e) != nullptr) throw;
    throw ParameterError(s.case_name + " " + std::to_string(Dim) + "D at --resolution "
                         + number(s.resolution) + ": " + e.what());
  } catch (const std::runtime_error& e) {
    // A failed run (invalid particle, time step collapse): reported, not a crash.
    outcome.run["status"] = "failed";
    outcome.run["error"] = e.what();
    outcome.error = e.what();
    outcome.ok = false;
  }
  write_outcome(outcome, s, n, clock.seconds());
  return outcome;
}

}  // namespace

std::string run_folder_name(const std::string& case_name, int dim, const std::string& variant,
                            double resolution) {
  return case_name + "-" + std::to_string(dim) + "d-" + variant + "-n" + number(resolution);
}

RunOutcome run_case(const CaseLibrary& library, const CaseRequest& request,
                    const RunOptions& options) {
  struct Ranks {
    explicit Ranks(const sv::Communicator* c) { run_ranks = c; }
    ~Ranks() { run_ranks = nullptr; }
  } scope(options.comm);
  switch (resolve_dimension(library, request)) {
    case 1:
      return run_in<1>(library, request, options);
    case 2:
      return run_in<2>(library, request, options);
    default:
      return run_in<3>(library, request, options);
  }
}

}  // namespace shockbench::verification
