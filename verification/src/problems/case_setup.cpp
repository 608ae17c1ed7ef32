#include <algorithm>
#include <stdexcept>

#include "problems/case_keys.hpp"

#include <shockbench/verification/config/case_regularization.hpp>
#include <shockbench/verification/config/memory_check.hpp>
#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/problems/problem_registry.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

std::vector<int> case_dims(ParameterSet& p) {
  std::vector<int> dims;
  for (double d : p.numbers("Case", "dims", Range::closed(1, 3))) dims.push_back(int(d));
  return dims;
}

// Applies every Scheme:key of the files and the command line to the scheme.
void read_scheme(ParameterSet& p, sv::Scheme& scheme) {
  for (const auto& key : p.keys("Scheme")) {
    if (key == "integrator") continue;  // a SimulationOptions field, read below
    const std::string value = p.text("Scheme", key);
    try {
      sv::set_parameter(scheme, key, value);
    } catch (const std::invalid_argument& e) {
      throw ParameterError(p.source_of("Scheme", key) + ": Scheme:" + key + " = '" + value
                           + "': " + e.what());
    }
  }
  const std::string integrator =
      p.choice("Scheme", "integrator", {"leapfrog_kdk", "predictor_corrector"}, "leapfrog_kdk");
  (void)integrator;  // read into SimulationOptions by the caller
}

MetricsSpec read_metrics(ParameterSet& p) {
  MetricsSpec m;
  m.profile = p.choice("Metrics", "profile", {"x", "r"}) == "x" ? ProfileCoordinate::x
                                                                : ProfileCoordinate::r;
  m.bins = static_cast<std::size_t>(p.integer("Metrics", "bins", Range::closed(2, 100000), 100));
  const std::string window = m.profile == ProfileCoordinate::x ? "x_window" : "r_window";
  const auto w = p.numbers("Metrics", window, Range{}, std::vector<double>{-1e300, 1e300});
  if (w.size() != 2 || !(w[1] > w[0])) {
    throw ParameterError(p.source_of("Metrics", window) + ": Metrics:" + window
                         + " must be [lo, hi] with hi > lo");
  }
  m.window_lo = w[0];
  m.window_hi = w[1];
  m.mask.jump_window_h = p.number("Metrics", "jump_window_h", Range::non_negative(), 0.0);
  m.mask.origin_window_h = p.number("Metrics", "origin_window_h", Range::non_negative(), 0.0);
  return m;
}

// The scheme of the variant with the case's gas, the integrator, the neighbour skin and the
// metrics.
void read_scheme_settings(ParameterSet& p, const std::string& variant, CaseSettings& s) {
  s.scheme.gamma = p.number(kIC, "gamma", Range::above(1.0));
  read_scheme(p, s.scheme);
  s.scheme.name = variant;
  s.scheme.gamma = p.number(kIC, "gamma", Range::above(1.0));  // the case's gas wins
  try {
    s.scheme.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("Scheme (variant ") + variant + "): " + e.what());
  }
  s.options.integrator = solver::parse_integrator(p.text("Scheme", "integrator"));
  s.options.skin = p.number("Run", "skin", Range::closed(0.0, 1.0), 0.15);
  s.options.individual_steps =
      p.choice("Run", "timesteps", {"global", "individual"}, "global") == "individual";
  s.options.bin_limit = static_cast<int>(p.integer("Run", "bin_limit", Range::closed(0.0, 8.0), 2));
  s.options.wake_up = p.flag("Run", "wake_up", true);
  if (s.options.individual_steps && s.options.integrator != solver::Integrator::leapfrog_kdk)
    throw ParameterError("Run:timesteps: individual needs Scheme:integrator leapfrog_kdk, not "
                         + std::string(solver::to_string(s.options.integrator)));
  s.metrics = read_metrics(p);
}

// end_time_2d, snapshots_3d; ladder_1d, quick_2d; lattice_3d: the keys a case may give per
// dimension.
bool is_per_dimension_key(const std::string& section, const std::string& key) {
  const auto bases = section == "Case"         ? std::vector<std::string>{"end_time", "snapshots"}
                     : section == "Resolution" ? std::vector<std::string>{"ladder", "quick"}
                                               : std::vector<std::string>{"lattice"};
  for (const auto& base : bases) {
    if (key.size() == base.size() + 3 && key.compare(0, base.size(), base) == 0
        && key[base.size()] == '_' && key[base.size() + 1] >= '1' && key[base.size() + 1] <= '3'
        && key[base.size() + 2] == 'd') {
      return true;
    }
  }
  return false;
}

// The problem-independent settings of the case, in the order they have to be read: the problem,
// the times, the resolution (recorded as Run keys), the scheme and the metrics.
CaseSettings read_settings(ParameterSet& p, const CaseLibrary& library, const CaseRequest& request,
                           int dim) {
  CaseSettings s;
  s.case_name = request.case_name;
  s.variant = request.variant;
  s.variant_description = library.variant_description(request.variant);
  s.problem = p.choice("Case", "problem", problem_names());
  s.description = p.text("Case", "description", "");
  s.dim = dim;
  case_dims(p);
  s.end_time = per_dim_number(p, "Case", "end_time", dim, Range::positive());
  s.snapshots = int(p.integer("Case", "snapshots", Range::closed(1, 10000), 1));
  // The per-dimension forms of a key (end_time_2d, ladder_3d, ...) are allowed whichever
  // dimension runs; any other key still has to be read to be allowed, so a misspelt key fails.
  for (const char* section : {"Case", "Resolution", "InitialConditions"}) {
    for (const auto& key : p.keys(section)) {
      if (is_per_dimension_key(section, key)) p.allow(section, key);
    }
  }
  p.allow("Resolution", "default");
  p.allow("Variant", "description");
  s.resolution = request.resolution > 0 ? request.resolution
                                        : p.number("Resolution", "default", Range::positive());
  if (!(s.resolution > 0)) throw ParameterError("--resolution: must be > 0");
  p.set("Run", "resolution", std::to_string(s.resolution), "command line");
  p.set("Run", "dim", std::to_string(dim), "command line");
  p.set("Run", "variant", request.variant, "command line");
  p.allow("Run", "resolution");
  p.allow("Run", "dim");
  p.allow("Run", "variant");
  read_scheme_settings(p, request.variant, s);
  return s;
}

// The run's memory limit: Run:memory_limit (GiB) or the machine's available memory, which is
// not recorded as a key: it would enter the configuration hash, and a suite could not be resumed.
double memory_limit(ParameterSet& p) {
  return p.has("Run", "memory_limit") ? p.number("Run", "memory_limit", Range::positive()) * kGiB
                                      : available_memory_bytes();
}

// The window key, its source and the end time key of the case, for check_metric_window.
MetricWindowContext window_context(const ParameterSet& p, const CaseSettings& s) {
  MetricWindowContext c;
  c.window_key = s.metrics.profile == ProfileCoordinate::x ? "x_window" : "r_window";
  c.window_source = p.source_of("Metrics", c.window_key);
  if (c.window_source.empty()) c.window_source = "case " + s.case_name;
  c.window_key = "Metrics:" + c.window_key;
  c.end_time_key = "Case:" + key_for_dim(p, "Case", "end_time", s.dim);
  c.end_time = s.end_time;
  c.gamma = s.scheme.gamma;
  return c;
}

}  // namespace

void check_metric_window(const std::vector<MetricFeature>& features, const MetricsSpec& spec,
                         const MetricWindowContext& context) {
  const double margin = kFeatureMarginFraction * (spec.window_hi - spec.window_lo);
  const bool lower_edge = spec.profile == ProfileCoordinate::x || spec.window_lo > 0.0;
  const char* coordinate = spec.profile == ProfileCoordinate::x ? "x" : "r";
  for (const auto& f : features) {
    const bool below = lower_edge && f.position < spec.window_lo + margin;
    const bool above = f.position > spec.window_hi - margin;
    if (!below && !above) continue;
    throw ParameterError(
        context.window_source + ": " + context.window_key + " [" + formatted("%g", spec.window_lo)
        + ", " + formatted("%g", spec.window_hi) + "] does not contain " + f.name + " at "
        + coordinate + " = " + formatted("%.4g", f.position) + " at t = "
        + formatted("%g", context.end_time) + " (gamma " + formatted("%g", context.gamma)
        + ") with a margin of " + formatted("%g", 100 * kFeatureMarginFraction) + "% of its width ("
        + formatted("%.3g", margin) + "): widen the window or " + (above ? "shorten " : "change ")
        + context.end_time_key);
  }
}

int resolve_dimension(const CaseLibrary& library, const CaseRequest& request) {
  ParameterSet p = library.case_parameters(request.case_name);
  const auto dims = case_dims(p);
  if (dims.empty()) throw ParameterError("case " + request.case_name + ": Case:dims is empty");
  if (request.dim == 0) return dims.front();
  if (std::find(dims.begin(), dims.end(), request.dim) == dims.end()) {
    std::string allowed;
    for (int d : dims) allowed += (allowed.empty() ? "" : ", ") + std::to_string(d);
    throw ParameterError("--dim: case " + request.case_name + " runs in " + allowed
                         + " dimensions, not " + std::to_string(request.dim));
  }
  return request.dim;
}

std::vector<double> resolution_ladder(const CaseLibrary& library, const std::string& case_name,
                                      int dim, const std::string& kind) {
  ParameterSet p = library.case_parameters(case_name);
  return p.numbers("Resolution", dim_key(kind, dim), Range::positive());
}

template <int Dim>
PreparedCase<Dim> prepare_case(const CaseLibrary& library, const CaseRequest& request) {
  PreparedCase<Dim> out;
  ParameterSet& p = out.parameters;
  p = library.case_parameters(request.case_name);
  p.merge(library.variant_parameters(request.variant));
  for (const auto& o : request.overrides) p.set_override(o);
  out.settings = read_settings(p, library, request, Dim);
  CaseSettings& s = out.settings;
  out.problem = find_problem(s.problem);

  out.regularization = read_regularization<Dim>(p, s.scheme.kernel, s.scheme.eta, s.resolution);
  // Regularized runs remove at once (simulation.hpp says why); Run:defer_removals: false makes
  // any run do so.
  s.options.defer_removals =
      p.flag("Run", "defer_removals", true) && !out.regularization.has_value();
  const double limit = memory_limit(p);
  check_memory(out.problem->particle_estimate(p, s), Dim, limit);
  out.initial = out.problem->initial_state(out);
  out.boundary = out.problem->boundaries(out);
  if (s.options.individual_steps
      && (out.regularization || out.boundary.extended() || out.boundary.corner_fix.options.enabled))
    throw ParameterError(
        "Run:timesteps: individual is not supported yet with remaps (regularized variants), open "
        "faces, bodies or the corner fix (case "
        + s.case_name + ", variant " + s.variant + ")");
  p.check_all_used();
  // A metric whose window misses its feature would judge the run on the wrong part of it.
  if (const auto exact = out.problem->exact_solution(out)) {
    check_metric_window(out.problem->metric_features(*exact, s.end_time, s.metrics), s.metrics,
                        window_context(p, s));
  }
  return out;
}

template <int Dim>
PreparedCase<Dim> prepare_judgement(const CaseLibrary& library, const CaseRequest& request) {
  PreparedCase<Dim> out;
  ParameterSet& p = out.parameters;
  p = library.case_parameters(request.case_name);
  for (const auto& [name, value] : p.resolved()) {
    const auto colon = name.find(':');
    p.allow(name.substr(0, colon), name.substr(colon + 1));
  }
  for (const auto& o : request.overrides) p.set_override(o);
  CaseSettings& s = out.settings;
  s.case_name = request.case_name;
  s.variant = request.variant;
  s.problem = p.choice("Case", "problem", problem_names());
  s.description = p.text("Case", "description", "");
  s.dim = Dim;
  case_dims(p);
  s.end_time = per_dim_number(p, "Case", "end_time", Dim, Range::positive());
  s.resolution = request.resolution;
  s.scheme.gamma = p.number(kIC, "gamma", Range::above(1.0));
  s.metrics = read_metrics(p);
  out.problem = find_problem(s.problem);
  return out;
}

template PreparedCase<1> prepare_judgement<1>(const CaseLibrary&, const CaseRequest&);
template PreparedCase<2> prepare_judgement<2>(const CaseLibrary&, const CaseRequest&);
template PreparedCase<3> prepare_judgement<3>(const CaseLibrary&, const CaseRequest&);

template PreparedCase<1> prepare_case<1>(const CaseLibrary&, const CaseRequest&);
template PreparedCase<2> prepare_case<2>(const CaseLibrary&, const CaseRequest&);
template PreparedCase<3> prepare_case<3>(const CaseLibrary&, const CaseRequest&);

}  // namespace shockbench::verification
