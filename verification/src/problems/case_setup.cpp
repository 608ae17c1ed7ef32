#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <shockbench/solver/setups/lattice_density.hpp>
#include <shockbench/verification/config/case_regularization.hpp>
#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/run/memory_check.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;
namespace ref = shockbench::reference;

const std::string kIC = "InitialConditions";

std::string dim_key(const std::string& base, int dim) {
  return base + "_" + std::to_string(dim) + "d";
}

// The key to read of one that may be given per dimension (end_time_2d) or for all (end_time):
// the per-dimension key wins, unless the general one was given on the command line.
std::string key_for_dim(const ParameterSet& p, const std::string& section, const std::string& key,
                        int dim) {
  const std::string specific = dim_key(key, dim);
  const bool general_from_command_line =
      p.source_of(section, key) == "--set" && p.source_of(section, specific) != "--set";
  return p.has(section, specific) && !general_from_command_line ? specific : key;
}

double per_dim_number(ParameterSet& p, const std::string& section, const std::string& key, int dim,
                      Range range) {
  return p.number(section, key_for_dim(p, section, key, dim), range);
}

// The same for a choice (lattice_3d or lattice); the general key is read either way, so a case
// file may give both.
std::string per_dim_choice(ParameterSet& p, const std::string& section, const std::string& key,
                           int dim, const std::vector<std::string>& allowed,
                           const std::string& fallback) {
  const std::string general = p.choice(section, key, allowed, fallback);
  const std::string chosen = key_for_dim(p, section, key, dim);
  return chosen == key ? general : p.choice(section, chosen, allowed, fallback);
}

const std::vector<std::string> kLattices = {"cubic", "close_packed", "body_centred"};
constexpr long long kTransverseRows = 6;  // the Sod tube's right-side rows when a case gives none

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

template <int Dim>
sv::InitialConditions<Dim> sod_initial(ParameterSet& p, const CaseSettings& s) {
  sv::SodParams q;
  q.resolution = s.resolution;
  q.gamma = s.scheme.gamma;
  q.rho_left = p.number(kIC, "rho_left", Range::positive());
  q.p_left = p.number(kIC, "p_left", Range::positive());
  q.v_left = p.number(kIC, "v_left", Range{}, 0.0);
  q.rho_right = p.number(kIC, "rho_right", Range::positive());
  q.p_right = p.number(kIC, "p_right", Range::positive());
  q.v_right = p.number(kIC, "v_right", Range{}, 0.0);
  q.x_min = p.number(kIC, "x_min", Range{}, -0.5);
  q.x_diaphragm = p.number(kIC, "x_diaphragm", Range{}, 0.0);
  q.x_max = p.number(kIC, "x_max", Range{}, 0.5);
  if (!(q.x_min < q.x_diaphragm && q.x_diaphragm < q.x_max)) {
    throw ParameterError(p.source_of(kIC, "x_diaphragm")
                         + ": InitialConditions: need x_min < x_diaphragm < x_max");
  }
  q.lattice = sv::parse_lattice(per_dim_choice(p, kIC, "lattice", Dim, kLattices, "cubic"));
  q.transverse_rows =
      int(p.integer(kIC, "transverse_rows", Range::closed(2, 4096), kTransverseRows));
  q.x_faces = sv::parse_face_kind(p.choice(kIC, "x_faces", {"wall", "open"}, "wall"));
  q.smoothing_width = p.number(kIC, "smoothing_width", Range::non_negative(), 0.0);
  q.eta = s.scheme.eta;
  q.alpha = s.scheme.alpha;
  auto ic = sv::sod_shock_tube<Dim>(q);
  if (p.flag(kIC, "calibrate_density", true)) {
    // Masses scaled by 1/S so that SPH's own summation density of both undisturbed lattices is
    // the state's density (lattice_density.hpp); otherwise a resolution-independent bias of
    // S - 1 (1.8e-3 in 1D at eta = 1.2) floors the density error and the convergence order.
    const double factor =
        sv::lattice_summation_factor<Dim>(s.scheme.kernel, q.lattice, s.scheme.eta,
                                          s.scheme.smoothing == sv::SmoothingMode::adaptive);
    for (double& m : ic.particles.m) m /= factor;
  }
  return ic;
}

template <int Dim>
sv::InitialConditions<Dim> sedov_initial(ParameterSet& p, const CaseSettings& s, bool regularized) {
  sv::SedovParams q;
  q.resolution = s.resolution;
  // A particle at the origin needs an odd row count (25 at resolution 24, spacing 1/25), while
  // the regularization lattice has 1 / resolution: transferred onto it, the uniform gas beat
  // against it (masses off by up to 30% a quarter of the box out) and the refinement indicator
  // flagged the whole box. Regularized runs start on that lattice itself (even count, the origin
  // between particles).
  if (regularized) q.centre = sv::LatticeCentre::origin_between_particles;
  q.gamma = s.scheme.gamma;
  q.rho0 = p.number(kIC, "rho0", Range::positive());
  q.p0 = p.number(kIC, "p0", Range::non_negative());
  q.energy = p.number(kIC, "energy", Range::positive());
  q.half_size = p.number(kIC, "half_size", Range::positive(), 0.5);
  q.deposit_h = p.number(kIC, "deposit_h", Range::positive(), 2.0);
  q.lattice = sv::parse_lattice(p.choice(kIC, "lattice", kLattices, "cubic"));
  q.faces = sv::parse_face_kind(p.choice(kIC, "faces", {"periodic", "wall"}, "periodic"));
  q.eta = s.scheme.eta;
  q.alpha = s.scheme.alpha;
  return sv::sedov_blast<Dim>(q);
}

template <int Dim>
sv::InitialConditions<Dim> noh_initial(ParameterSet& p, const CaseSettings& s) {
  sv::NohParams q;
  q.resolution = s.resolution;
  q.gamma = s.scheme.gamma;
  q.rho0 = p.number(kIC, "rho0", Range::positive());
  q.speed = p.number(kIC, "speed", Range::positive());
  q.p0 = p.number(kIC, "p0", Range::non_negative());
  q.half_size = p.number(kIC, "half_size", Range::positive(), 1.0);
  q.lattice = sv::parse_lattice(p.choice(kIC, "lattice", kLattices, "cubic"));
  q.eta = s.scheme.eta;
  q.alpha = s.scheme.alpha;
  return sv::noh_implosion<Dim>(q);
}

}  // namespace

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

// end_time_2d, snapshots_3d; ladder_1d, quick_2d; lattice_3d: the keys a case may give per
// dimension.
static bool is_per_dimension_key(const std::string& section, const std::string& key) {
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

std::vector<double> resolution_ladder(const CaseLibrary& library, const std::string& case_name,
                                      int dim, const std::string& kind) {
  ParameterSet p = library.case_parameters(case_name);
  return p.numbers("Resolution", dim_key(kind, dim), Range::positive());
}

// An upper estimate of a case's particle count, from its extent and resolution alone, so a run
// too large for the machine is refused before anything is allocated.
double particle_estimate(ParameterSet& p, const CaseSettings& s) {
  ParameterSet r = p;  // a copy: the set-up reads and checks the keys itself
  const double n = s.resolution;
  if (s.problem == "sod") {
    const double length =
        r.number(kIC, "x_max", Range{}, 0.5) - r.number(kIC, "x_min", Range{}, -0.5);
    const double ratio =
        r.number(kIC, "rho_left", Range{}, 1.0) / r.number(kIC, "rho_right", Range{}, 1.0);
    const double rows = r.number(kIC, "transverse_rows", Range{}, double(kTransverseRows));
    const double across = rows * std::pow(std::abs(ratio), 1.0 / s.dim) + 2.0;
    return std::abs(length) * n * std::pow(across, s.dim - 1);
  }
  if (s.problem == "sedov" || s.problem == "noh") {
    const double half = r.number(kIC, "half_size", Range{}, s.problem == "noh" ? 1.0 : 0.5);
    return std::pow(2.0 * std::abs(half) * n + 2.0, s.dim);
  }
  return n * n * 16.0;  // the flow cases: at most a few units of length on a side
}

template <int Dim>
PreparedCase<Dim> prepare_case(const CaseLibrary& library, const CaseRequest& request) {
  PreparedCase<Dim> out;
  ParameterSet& p = out.parameters;
  p = library.case_parameters(request.case_name);
  p.merge(library.variant_parameters(request.variant));
  for (const auto& o : request.overrides) p.set_override(o);

  CaseSettings& s = out.settings;
  s.case_name = request.case_name;
  s.variant = request.variant;
  s.variant_description = library.variant_description(request.variant);
  s.problem = p.choice("Case", "problem", {"sod", "sedov", "noh", "wedge", "windtunnel_step"});
  s.description = p.text("Case", "description", "");
  s.dim = Dim;
  case_dims(p);
  s.end_time = per_dim_number(p, "Case", "end_time", Dim, Range::positive());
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
  p.set("Run", "dim", std::to_string(Dim), "command line");
  p.set("Run", "variant", request.variant, "command line");
  p.allow("Run", "resolution");
  p.allow("Run", "dim");
  p.allow("Run", "variant");

  s.scheme.gamma = p.number(kIC, "gamma", Range::above(1.0));
  read_scheme(p, s.scheme);
  s.scheme.name = request.variant;
  s.scheme.gamma = p.number(kIC, "gamma", Range::above(1.0));  // the case's gas wins
  try {
    s.scheme.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("Scheme (variant ") + request.variant + "): " + e.what());
  }
  s.options.integrator = solver::parse_integrator(p.text("Scheme", "integrator"));
  s.options.skin = p.number("Run", "skin", Range::closed(0.0, 1.0), 0.15);
  s.metrics = read_metrics(p);

  out.regularization = read_regularization<Dim>(p, s.scheme.kernel, s.scheme.eta, s.resolution);
  // Regularized runs remove at once (simulation.hpp says why); Run:defer_removals: false makes
  // any run do so.
  s.options.defer_removals =
      p.flag("Run", "defer_removals", true) && !out.regularization.has_value();
  // The machine's available memory is not recorded as a key: it would enter the configuration
  // hash, and a suite could not be resumed.
  const double memory_limit = p.has("Run", "memory_limit")
                                  ? p.number("Run", "memory_limit", Range::positive()) * kGiB
                                  : available_memory_bytes();
  check_memory(particle_estimate(p, s), Dim, memory_limit);
  if (s.problem == "sod") out.initial = sod_initial<Dim>(p, s);
  if (s.problem == "sedov") out.initial = sedov_initial<Dim>(p, s, out.regularization.has_value());
  if (s.problem == "noh") out.initial = noh_initial<Dim>(p, s);
  out.boundary = out.initial.boundary;
  if (is_flow_problem(s.problem)) {
    if constexpr (Dim == 2) {
      FlowSetup f = flow_setup(p, s.scheme, s.options, s.resolution, s.problem);
      out.initial = std::move(f.initial);
      out.boundary = std::move(f.boundary);
      out.flow = f.geometry;
    } else {
      throw ParameterError("--dim: case " + request.case_name + " runs in 2 dimensions only");
    }
  }
  p.check_all_used();
  return out;
}

template <int Dim>
ExactSolution exact_solution_of(const PreparedCase<Dim>& prepared) {
  ParameterSet p = prepared.parameters;  // a copy: reading marks keys, nothing else changes
  const std::string& problem = prepared.settings.problem;
  if (is_flow_problem(problem)) {
    throw ParameterError("case " + prepared.settings.case_name + ": problem " + problem
                         + " has no exact solution");
  }
  const double gamma = prepared.settings.scheme.gamma;
  if (problem == "sod") {
    ref::RiemannProblem r;
    r.gamma = gamma;
    r.left = {p.number(kIC, "rho_left", Range{}), p.number(kIC, "v_left", Range{}),
              p.number(kIC, "p_left", Range{})};
    r.right = {p.number(kIC, "rho_right", Range{}), p.number(kIC, "v_right", Range{}),
               p.number(kIC, "p_right", Range{})};
    r.x0 = p.number(kIC, "x_diaphragm", Range{});
    return ExactSolution(ref::RiemannSolution(r));
  }
  const auto geometry = Dim == 1   ? ref::Geometry::planar
                        : Dim == 2 ? ref::Geometry::cylindrical
                                   : ref::Geometry::spherical;
  if (problem == "sedov") {
    ref::SedovParameters q;
    q.geometry = geometry;
    q.gamma = gamma;
    q.energy = p.number(kIC, "energy", Range{});
    q.rho0 = p.number(kIC, "rho0", Range{});
    q.p0 = p.number(kIC, "p0", Range{});
    // A 1D blast deposits E over both sides of x = 0; Kamm & Timmes's planar E is one side's.
    if (Dim == 1) q.energy *= 0.5;
    return ExactSolution(ref::SedovSolution(q));
  }
  ref::NohParameters q;
  q.geometry = geometry;
  q.gamma = gamma;
  q.rho0 = p.number(kIC, "rho0", Range{});
  q.u0 = -p.number(kIC, "speed", Range{});
  q.p0 = 0.0;  // the exact solution is for cold gas; the run's p0 only keeps SPH's u > 0
  return ExactSolution(ref::NohSolution(q));
}

template PreparedCase<1> prepare_case<1>(const CaseLibrary&, const CaseRequest&);
template PreparedCase<2> prepare_case<2>(const CaseLibrary&, const CaseRequest&);
template PreparedCase<3> prepare_case<3>(const CaseLibrary&, const CaseRequest&);
template ExactSolution exact_solution_of<1>(const PreparedCase<1>&);
template ExactSolution exact_solution_of<2>(const PreparedCase<2>&);
template ExactSolution exact_solution_of<3>(const PreparedCase<3>&);

}  // namespace shockbench::verification
