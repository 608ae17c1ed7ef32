#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/verification/config/build_info.hpp>
#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/judge/judge.hpp>
#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/run/judgement.hpp>
#include <shockbench/verification/snapshots/snapshot_formats.hpp>

namespace shockbench::verification {
namespace {

namespace fs = std::filesystem;
namespace sv = shockbench::solver;

// Gamma as a file stores it (SWIFT: a float) matches the case's to this relative tolerance.
constexpr double kGammaTolerance = 1e-6;

std::string dims_text(const std::vector<double>& dims) {
  std::string out;
  for (double d : dims) out += (out.empty() ? "" : ", ") + short_text(d);
  return out;
}

bool overrides_key(const std::vector<std::string>& overrides, const std::string& key) {
  return std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) {
    return o.compare(0, key.size() + 1, key + "=") == 0;
  });
}

// The dimension every snapshot shares, checked against --dim and the case's dimensions.
int common_dimension(const CaseLibrary& library, const JudgeRequest& request,
                     const std::vector<ParticleTable>& tables) {
  const int dim = request.dim != 0 ? request.dim : tables.front().dim;
  for (const auto& t : tables) {
    if (t.dim == dim) continue;
    if (request.dim != 0)
      throw ParameterError(t.file.string() + ": a " + std::to_string(t.dim)
                           + "D snapshot, not --dim " + std::to_string(dim));
    throw ParameterError(t.file.string() + ": a " + std::to_string(t.dim) + "D snapshot, but "
                         + tables.front().file.string() + " is " + std::to_string(dim)
                         + "D (judge takes snapshots of one dimension)");
  }
  ParameterSet p = library.case_parameters(request.case_name);
  const std::vector<double> dims = p.numbers("Case", "dims", Range::closed(1, 3));
  if (std::find(dims.begin(), dims.end(), double(dim)) == dims.end())
    throw ParameterError(tables.front().file.string() + ": a " + std::to_string(dim)
                         + "D snapshot, but --case " + request.case_name + " runs in "
                         + dims_text(dims) + " dimensions");
  return dim;
}

// A folder name for each snapshot's run folder, unique among them.
std::string unique_folder(const std::string& base, const std::vector<JudgedSnapshot>& done) {
  std::string name = base;
  for (int k = 2;; ++k) {
    const bool taken = std::any_of(done.begin(), done.end(),
                                   [&](const JudgedSnapshot& s) { return s.run.folder == name; });
    if (!taken) return name;
    name = base + "-" + std::to_string(k);
  }
}

// What judge assumed of the file's units, or null when they are 1 (or the layout has none).
nlohmann::json units_json(const ParticleTable& t) {
  return t.units.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.units);
}

nlohmann::json run_description(const JudgedSnapshot& s, const CaseSettings& settings) {
  nlohmann::json notes = s.table.notes;
  return {{"case", settings.case_name},
          {"problem", settings.problem},
          {"description", settings.description},
          {"dim", s.run.request.dim},
          {"variant", s.run.request.variant},
          {"resolution", s.run.request.resolution},
          {"particles", s.table.size()},
          {"steps", s.table.steps},
          {"t_end", s.time},
          {"gamma", s.gamma},
          {"snapshot", s.table.file.string()},
          {"format", std::string(to_string(s.table.format))},
          {"notes", notes},
          {"units", units_json(s.table)},
          {"overrides", s.run.request.overrides},
          {"judged_by", "shockbench judge"},
          {"git_commit", git_commit()},
          {"machine", machine_description()},
          {"status", "ok"}};
}

template <int Dim>
JudgedSnapshot judge_one(const CaseLibrary& library, const JudgeRequest& request,
                         ParticleTable table, double label,
                         const std::vector<JudgedSnapshot>& done) {
  JudgedSnapshot out;
  const std::string name = table.file.string();
  CaseRequest cr;
  cr.case_name = request.case_name;
  cr.dim = Dim;
  cr.variant = table.variant;
  cr.overrides = request.overrides;
  cr.resolution = label > 0                      ? label
                  : table.resolution.has_value() ? *table.resolution
                                                 : double(table.size());
  PreparedCase<Dim> prepared = prepare_judgement<Dim>(library, cr);
  ParameterSet& p = prepared.parameters;
  // 0: not given (both must be > 0 when they are).
  const double time =
      p.has("Snapshot", "time") ? p.number("Snapshot", "time", Range::positive()) : 0.0;
  const double eta =
      p.has("Snapshot", "eta") ? p.number("Snapshot", "eta", Range::positive()) : 0.0;
  const std::vector<double> origin = p.has("Snapshot", "origin")
                                         ? p.numbers("Snapshot", "origin", Range{})
                                         : std::vector<double>{};
  if (!origin.empty() && origin.size() != std::size_t(Dim) && origin.size() != 3)
    throw ParameterError("--set Snapshot:origin: needs " + std::to_string(Dim)
                         + " coordinates (or 3), not " + std::to_string(origin.size()));
  p.check_all_used();
  const CaseSettings& s = prepared.settings;
  const std::optional<ExactSolution> exact = prepared.problem->exact_solution(prepared);
  if (!exact)
    throw ParameterError("--case " + s.case_name + ": problem " + s.problem
                         + " has no exact solution to judge against (judge takes sod, sedov, noh)");

  const double gamma = s.scheme.gamma;
  if (table.gamma && !overrides_key(request.overrides, "InitialConditions:gamma")
      && std::abs(*table.gamma - gamma) > kGammaTolerance * gamma) {
    throw ParameterError(name + ": adiabatic index " + short_text(*table.gamma) + " ("
                         + table.gamma_source + ") differs from case " + s.case_name
                         + "'s InitialConditions:gamma = " + short_text(gamma)
                         + "; --set InitialConditions:gamma=G says which to use");
  }
  if (time > 0) {
    if (table.time)
      table.notes.push_back("Snapshot:time replaces the file's t = " + short_text(*table.time));
    table.time = time;
  }
  if (!table.time) throw ParameterError(name + ": holds no time (give --set Snapshot:time=T)");
  if (!(*table.time > 0) || !std::isfinite(*table.time))
    throw ParameterError(name + ": time " + short_text(*table.time)
                         + " is not > 0 (the exact solutions start from a discontinuity at t = 0)");
  for (auto& x : table.x) {
    for (std::size_t k = 0; k < origin.size() && k < 3; ++k) x[k] -= origin[k];
  }
  complete_fields(table, gamma, eta);
  if (s.metrics.profile == ProfileCoordinate::r && origin.empty()
      && std::all_of(table.x.begin(), table.x.end(), [](const auto& x) {
           return x[0] >= 0 && (Dim < 2 || x[1] >= 0) && (Dim < 3 || x[2] >= 0);
         })) {
    std::string centre = "centre";
    if (!table.box_size.empty()) {
      centre.clear();
      for (int k = 0; k < Dim; ++k) {
        const double length = table.box_size[std::min<std::size_t>(k, table.box_size.size() - 1)];
        centre += (k ? "," : "") + short_text(0.5 * length);
      }
    }
    table.notes.push_back(
        "every coordinate is >= 0: a blast at the centre of the box needs --set "
        "Snapshot:origin=["
        + centre + "]");
  }

  const sv::ParticleSet<Dim> particles = to_particle_set<Dim>(table);
  ErrorRow base;
  base.case_name = s.case_name;
  base.variant = cr.variant;
  base.resolution = cr.resolution;
  base.steps = table.steps;
  base.wall_s = 0.0;
  Judgement j;
  try {
    j = judge_particles(*prepared.problem, *exact, particles, particles.size(), *table.time,
                        s.metrics, base);
  } catch (const std::invalid_argument& e) {
    double lo = 1e300, hi = -1e300;
    for (const auto& x : table.x) lo = std::min(lo, x[0]), hi = std::max(hi, x[0]);
    throw ParameterError(name + ": cannot be judged as case " + s.case_name + " (" + e.what()
                         + "); x spans [" + short_text(lo) + ", " + short_text(hi)
                         + "]: the case's Metrics window, or --set Snapshot:origin, must fit it");
  }
  out.time = *table.time;
  out.gamma = gamma;
  out.profile = s.metrics.profile;
  out.table = std::move(table);
  out.run.request = cr;
  out.run.on_ladder = true;
  out.run.folder =
      unique_folder(run_folder_name(s.case_name, Dim, cr.variant, cr.resolution), done);
  out.outcome.ok = true;
  out.outcome.errors = std::move(j.errors);
  out.outcome.metrics = std::move(j.metrics);
  out.outcome.folder = out.run.folder;
  out.sampled = std::move(j.sampled);
  out.exact = exact;
  out.outcome.run = run_description(out, s);
  return out;
}

const JudgedSnapshot& snapshot_for(const JudgeResult& r, const CaseRequest& request) {
  if (request.dim != r.dim)
    throw std::runtime_error("needs a " + std::to_string(request.dim) + "D run; the snapshots are "
                             + std::to_string(r.dim) + "D");
  const JudgedSnapshot* found = nullptr;
  std::string labels;
  for (const auto& s : r.snapshots) {
    labels += (labels.empty() ? "" : ", ") + short_text(s.run.request.resolution);
    if (s.run.request.resolution != request.resolution) continue;
    if (found)
      throw std::runtime_error("two snapshots have resolution " + short_text(request.resolution));
    found = &s;
  }
  if (!found)
    throw std::runtime_error("no snapshot has resolution " + short_text(request.resolution)
                             + " (the snapshots': " + labels + "; --resolution labels them)");
  return *found;
}

void judge_gates(JudgeResult& r, const std::vector<Gate>& gates) {
  for (const Gate& g : gates) {
    if (g.case_name != r.case_name || g.dim != r.dim) {
      ++r.gates_of_other_cases;
      continue;
    }
    SuiteGate sg;
    sg.gate = g;
    sg.gate.variant = r.snapshots.front().run.request.variant;
    auto provider = [&](const CaseRequest& request) -> RunOutcome {
      const JudgedSnapshot& s = snapshot_for(r, request);
      for (const auto& row : s.outcome.errors) {
        if (sg.mask.empty() && row.field == g.field && row.weighting == g.weighting
            && row.profile == g.profile)
          sg.mask = row.mask;
      }
      return s.outcome;
    };
    try {
      if (g.quantity == "conservation")
        throw std::runtime_error(
            "a snapshot holds no conservation record (judge bounds norm, order, metric, "
            "norm_ratio and metric_ratio)");
      sg.result = evaluate_gate(sg.gate, provider);
    } catch (const std::exception& e) {
      sg.error = e.what();
      sg.result.pass = false;
      sg.result.value = std::nan("");
      sg.result.message = g.id + ": not judged: " + sg.error;
    }
    r.plan.gates.push_back(sg.gate);
    r.gates.push_back(std::move(sg));
  }
  if (r.gates.empty())
    throw ParameterError("--gates: no gate names case " + r.case_name + " in "
                         + std::to_string(r.dim) + "D (the file has "
                         + std::to_string(r.gates_of_other_cases) + " gates for other cases)");
}

template <int Dim>
void judge_all(const CaseLibrary& library, const JudgeRequest& request,
               std::vector<ParticleTable>& tables, JudgeResult& r) {
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const double label = request.resolutions.empty() ? 0.0 : request.resolutions[i];
    r.snapshots.push_back(
        judge_one<Dim>(library, request, std::move(tables[i]), label, r.snapshots));
  }
}

template <int Dim>
void write_report_snapshot(const JudgedSnapshot& s, const fs::path& folder) {
  const sv::ParticleSet<Dim> particles = to_particle_set<Dim>(s.table);
  sv::SnapshotMetadata<Dim> m;
  m.time = s.time;
  m.step = std::int64_t(s.table.steps);
  for (int k = 0; k < Dim; ++k) {
    m.box.lo[k] = 1e300;
    m.box.hi[k] = -1e300;
    for (const auto& x : particles.x) {
      m.box.lo[k] = std::min(m.box.lo[k], x[k]);
      m.box.hi[k] = std::max(m.box.hi[k], x[k]);
    }
  }
  m.code_version = code_version();
  m.git_commit = git_commit();
  m.scheme_name = s.run.request.variant;
  m.parameters.emplace_back("Run:resolution", exact_text(s.run.request.resolution));
  m.parameters.emplace_back("InitialConditions:gamma", exact_text(s.gamma));
  m.parameters.emplace_back("Judge:snapshot", s.table.file.string());
  const fs::path file = folder / "snapshot_0000.h5";
  sv::write_snapshot<Dim>(file, particles, particles.size(), m);
  write_reference(s.sampled, *s.exact, s.time, file);
}

// The request's own checks, before any file is read: `count` snapshots or tables.
void check_request(const CaseLibrary& library, const JudgeRequest& request, std::size_t count) {
  if (count == 0) throw ParameterError("SNAPSHOT: at least one file is required");
  if (request.case_name.empty())
    throw ParameterError("--case: required (the case whose exact solution judges the snapshots)");
  if (!request.resolutions.empty() && request.resolutions.size() != count)
    throw ParameterError("--resolution: " + std::to_string(request.resolutions.size())
                         + " labels for " + std::to_string(count)
                         + " snapshots (one per snapshot, in order)");
  (void)library.case_parameters(request.case_name);  // an unknown case before any file is read
}

// judge_tables once the request is checked.
JudgeResult judge_checked(const CaseLibrary& library, const JudgeRequest& request,
                          std::vector<ParticleTable>& tables, const std::vector<Gate>* gates) {
  JudgeResult r;
  r.case_name = request.case_name;
  r.dim = common_dimension(library, request, tables);
  if (r.dim == 1) judge_all<1>(library, request, tables, r);
  if (r.dim == 2) judge_all<2>(library, request, tables, r);
  if (r.dim == 3) judge_all<3>(library, request, tables, r);
  for (const auto& s : r.snapshots) {
    r.plan.runs.push_back(s.run);
    r.outcomes.push_back(s.outcome);
  }
  r.fits = fit_suite(r.plan, r.outcomes);
  if (gates) judge_gates(r, *gates);
  return r;
}

}  // namespace

JudgeResult judge_snapshots(const CaseLibrary& library, const JudgeRequest& request,
                            const std::vector<Gate>* gates) {
  check_request(library, request, request.snapshots.size());
  std::vector<ParticleTable> tables;
  for (const auto& file : request.snapshots)
    tables.push_back(read_particle_table(file, request.format, request.dim));
  return judge_checked(library, request, tables, gates);
}

JudgeResult judge_tables(const CaseLibrary& library, const JudgeRequest& request,
                         std::vector<ParticleTable> tables, const std::vector<Gate>* gates) {
  check_request(library, request, tables.size());
  return judge_checked(library, request, tables, gates);
}

std::string judge_summary(const JudgeResult& r) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "judge %s %dD: %zu snapshot%s against the exact solution\n",
                r.case_name.c_str(), r.dim, r.snapshots.size(), r.snapshots.size() == 1 ? "" : "s");
  out += line;
  for (const auto& s : r.snapshots) {
    std::snprintf(line, sizeof line,
                  "%s: %s, %zu particles, t = %g, gamma = %g, resolution %g (folder %s)\n",
                  s.table.file.string().c_str(), std::string(to_string(s.table.format)).c_str(),
                  s.table.size(), s.time, s.gamma, s.run.request.resolution, s.run.folder.c_str());
    out += line;
    for (const auto& note : s.table.notes) out += "  note: " + note + "\n";
    if (!s.table.units.empty()) out += "  units: " + s.table.units + "\n";
    std::snprintf(line, sizeof line, "  %-5s %-9s %-9s %12s %12s %12s   mask\n", "field",
                  "weighting", "profile", "L1", "L2", "Linf");
    out += line;
    for (const auto& e : s.outcome.errors) {
      std::snprintf(line, sizeof line, "  %-5s %-9s %-9s %12.4e %12.4e %12.4e   %s\n",
                    e.field.c_str(), e.weighting.c_str(), e.profile.c_str(), e.L1, e.L2, e.Linf,
                    e.mask.c_str());
      out += line;
    }
    for (const auto& [k, v] : s.outcome.metrics.items()) {
      if (v.is_number()) {
        std::snprintf(line, sizeof line, "  %s = %.6g\n", k.c_str(), v.get<double>());
        out += line;
      }
    }
  }
  if (!r.fits.empty()) {
    out += "convergence of L1 against the mean spacing (E ~ h^order):\n";
    std::snprintf(line, sizeof line, "  %-10s %-5s %-9s %-9s %3s %8s %22s %7s\n", "variant",
                  "field", "weighting", "profile", "n", "order", "95% interval", "R^2");
    out += line;
    for (const auto& f : r.fits) {
      const std::string ci = std::isfinite(f.fit.standard_error)
                                 ? "[" + formatted("%.3f", f.fit.ci95_low) + ", "
                                       + formatted("%.3f", f.fit.ci95_high) + "]"
                                 : "(two points)";
      std::snprintf(line, sizeof line, "  %-10s %-5s %-9s %-9s %3zu %8.3f %22s %7.4f\n",
                    f.variant.c_str(), f.field.c_str(), f.weighting.c_str(), f.profile.c_str(),
                    f.h.size(), f.fit.order, ci.c_str(), f.fit.r_squared);
      out += line;
    }
  }
  return out;
}

void write_judgement(const JudgeResult& r, const fs::path& out, const std::string& started,
                     double wall_s, bool snapshots) {
  std::vector<ErrorRow> rows;
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& s : r.snapshots) {
    rows.insert(rows.end(), s.outcome.errors.begin(), s.outcome.errors.end());
    metrics.push_back({{"snapshot", s.table.file.string()},
                       {"format", std::string(to_string(s.table.format))},
                       {"folder", "runs/" + s.run.folder},
                       {"resolution", s.run.request.resolution},
                       {"time", s.time},
                       {"units", units_json(s.table)},
                       {"metrics", s.outcome.metrics}});
  }
  fs::create_directories(out / "runs");
  for (const auto& s : r.snapshots) {
    const fs::path folder = out / "runs" / s.run.folder;
    fs::create_directories(folder);
    write_errors_files(folder, s.outcome.errors);
    sv::write_file_atomically(folder / "metrics.json", s.outcome.metrics.dump(1) + "\n");
    sv::write_file_atomically(folder / "run.json", s.outcome.run.dump(1) + "\n");
    write_exact_profile(s.sampled, *s.exact, s.time, s.profile == ProfileCoordinate::r,
                        folder / "exact.csv");
    if (snapshots) {
      if (r.dim == 1) write_report_snapshot<1>(s, folder);
      if (r.dim == 2) write_report_snapshot<2>(s, folder);
      if (r.dim == 3) write_report_snapshot<3>(s, folder);
    }
  }
  write_errors_files(out, rows);
  sv::write_file_atomically(out / "metrics.json", metrics.dump(1) + "\n");
  SuiteHeader header;
  header.suite = "judge";
  header.started = started;
  header.wall_s = wall_s;
  for (const auto& s : r.snapshots) {
    if (std::find(header.variants.begin(), header.variants.end(), s.run.request.variant)
        == header.variants.end())
      header.variants.push_back(s.run.request.variant);
  }
  nlohmann::json results = results_json(header, r.plan, r.outcomes, r.gates, r.fits);
  results["case"] = r.case_name;
  results["dim"] = r.dim;
  results["snapshots"] = metrics;
  sv::write_file_atomically(out / "results.json", results.dump(1) + "\n");
}

}  // namespace shockbench::verification
