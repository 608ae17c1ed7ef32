// `shockbench reference riemann|oblique|sedov|noh`: the exact solutions on the command line.
// Output is assembled in memory and printed only when complete, so bad input writes nothing to
// stdout: one line on stderr naming the option and what is allowed, and exit status 2.

#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include <shockbench/reference/noh.hpp>
#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/reference/riemann.hpp>
#include <shockbench/reference/sedov.hpp>
#include <shockbench/verification/config/text_input.hpp>
#include <shockbench/verification/gates/published_checks.hpp>

namespace shockbench::app {
namespace {

namespace ref = shockbench::reference;
using verification::parse_number;
using verification::parse_triple;

// Where to sample: cell centres of a range, or the positions of a file.
struct Positions {
  std::string lo_text, hi_text, at;
  int points = 0;
  bool has_range() const { return !lo_text.empty() || !hi_text.empty() || points != 0; }
};

std::vector<double> sample_positions(const Positions& pos, const char* lo_name, const char* hi_name,
                                     bool radial) {
  if (!pos.at.empty()) {
    if (pos.has_range()) {
      throw std::invalid_argument(std::string("--at: replaces ") + lo_name + " " + hi_name
                                  + " --points; give one or the other");
    }
    auto xs = verification::read_positions(pos.at);
    if (radial) {
      for (double r : xs) {
        if (r < 0) throw std::invalid_argument("--at: radius " + std::to_string(r) + " < 0");
      }
    }
    return xs;
  }
  const double lo = radial ? 0.0 : parse_number(pos.lo_text, lo_name);
  const double hi = parse_number(pos.hi_text, hi_name);
  if (pos.points < 1) {
    throw std::invalid_argument("--points: " + std::to_string(pos.points) + " must be >= 1");
  }
  if (!(hi > lo)) {
    throw std::invalid_argument(std::string(hi_name) + ": must be greater than "
                                + (radial ? std::string("0") : std::string(lo_name)));
  }
  std::vector<double> xs(static_cast<std::size_t>(pos.points));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    xs[i] = lo + (static_cast<double>(i) + 0.5) * (hi - lo) / pos.points;
  }
  return xs;
}

void check_format(const std::string& format, bool csv_allowed) {
  if (format == "json" || (csv_allowed && format == "csv")) return;
  throw std::invalid_argument("--format: '" + format + "' is not allowed (allowed: "
                              + (csv_allowed ? "csv, json" : "json") + ")");
}

// CSV with 17 significant digits, so a value read back is the value computed; inf stays "inf".
std::string csv_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string profile_csv(const char* coordinate, const std::vector<double>& xs,
                        const std::function<ref::FlowState(double)>& at) {
  std::string out = std::string(coordinate) + ",rho,u,p,e\n";
  for (double x : xs) {
    const ref::FlowState s = at(x);
    out += csv_number(x) + "," + csv_number(s.rho) + "," + csv_number(s.u) + "," + csv_number(s.p)
           + "," + csv_number(s.e) + "\n";
  }
  return out;
}

nlohmann::json profile_json(const char* coordinate, const std::vector<double>& xs,
                            const std::function<ref::FlowState(double)>& at) {
  nlohmann::json samples = nlohmann::json::array();
  for (double x : xs) {
    const ref::FlowState s = at(x);
    // nlohmann writes a non-finite double (e at the Sedov centre) as null.
    samples.push_back({{coordinate, x}, {"rho", s.rho}, {"u", s.u}, {"p", s.p}, {"e", s.e}});
  }
  return samples;
}

// Runs `body`, prints its output only on success, and turns every input error into one line.
void run_guarded(const std::string& command, const std::function<std::string()>& body) {
  try {
    const std::string out = body();
    std::fwrite(out.data(), 1, out.size(), stdout);
    set_exit_status(0);
  } catch (const std::exception& e) {
    std::cerr << "shockbench reference " << command << ": " << e.what() << "\n";
    set_exit_status(2);
  }
}

void add_riemann(CLI::App& parent) {
  struct Options {
    std::string gamma, left, right, x0, t, format = "csv";
    Positions pos;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = parent.add_subcommand(
      "riemann", "Exact Riemann problem of the 1D Euler equations (Toro 2009, ch. 4)");
  cmd->add_option("--gamma", o->gamma, "Ratio of specific heats, > 1")->required();
  cmd->add_option("--left", o->left, "Left state RHO,U,P (rho >= 0, p >= 0)")->required();
  cmd->add_option("--right", o->right, "Right state RHO,U,P (rho >= 0, p >= 0)")->required();
  cmd->add_option("--x0", o->x0, "Initial position of the discontinuity")->required();
  cmd->add_option("--t", o->t, "Time, >= 0 (0 gives the initial data)")->required();
  cmd->add_option("--xmin", o->pos.lo_text, "Left end of the sampled range");
  cmd->add_option("--xmax", o->pos.hi_text, "Right end of the sampled range");
  cmd->add_option("--points", o->pos.points, "Number of samples at cell centres, >= 1");
  cmd->add_option("--at", o->pos.at, "Sample at the positions in FILE, one per line (- = stdin)");
  cmd->add_option("--format", o->format, "csv (x,rho,u,p,e) or json")->capture_default_str();
  cmd->callback([o] {
    run_guarded("riemann", [&]() -> std::string {
      check_format(o->format, true);
      ref::RiemannProblem problem;
      problem.gamma = parse_number(o->gamma, "--gamma");
      const auto l = parse_triple(o->left, "--left", "RHO,U,P");
      const auto r = parse_triple(o->right, "--right", "RHO,U,P");
      problem.left = {l[0], l[1], l[2]};
      problem.right = {r[0], r[1], r[2]};
      problem.x0 = parse_number(o->x0, "--x0");
      const double t = parse_number(o->t, "--t");
      if (t < 0) throw std::invalid_argument("--t: " + o->t + " must be >= 0");
      if (o->pos.at.empty() && (o->pos.lo_text.empty() || o->pos.hi_text.empty())) {
        throw std::invalid_argument("--xmin, --xmax and --points are required (or --at FILE)");
      }
      const auto xs = sample_positions(o->pos, "--xmin", "--xmax", false);
      const ref::RiemannSolution solution(problem);
      const auto at = [&](double x) { return solution.state(x, t); };
      if (o->format == "csv") return profile_csv("x", xs, at);
      const nlohmann::json j = {{"p_star", solution.p_star()},
                                {"u_star", solution.u_star()},
                                {"rho_star_left", solution.rho_star_left()},
                                {"rho_star_right", solution.rho_star_right()},
                                {"left_wave", ref::to_string(solution.left_wave())},
                                {"right_wave", ref::to_string(solution.right_wave())},
                                {"vacuum", solution.vacuum()},
                                {"samples", profile_json("x", xs, at)}};
      return j.dump(2) + "\n";
    });
  });
}

void add_oblique(CLI::App& parent) {
  struct Options {
    std::string mach, theta, beta, gamma = "1.4", branch = "weak", format = "json";
  };
  auto o = std::make_shared<Options>();
  auto* cmd = parent.add_subcommand(
      "oblique", "Oblique shock of a perfect gas: theta-beta-M (NACA Report 1135)");
  cmd->add_option("--mach", o->mach, "Upstream Mach number, > 1")->required();
  auto* theta = cmd->add_option("--theta", o->theta, "Flow deflection in degrees, >= 0");
  auto* beta = cmd->add_option("--beta", o->beta, "Shock angle in degrees, asin(1/M)..90");
  theta->excludes(beta);
  cmd->add_option("--gamma", o->gamma, "Ratio of specific heats, > 1")->capture_default_str();
  cmd->add_option("--branch", o->branch, "weak or strong (with --theta)")->capture_default_str();
  cmd->add_option("--format", o->format, "json")->capture_default_str();
  cmd->callback([o] {
    run_guarded("oblique", [&]() -> std::string {
      check_format(o->format, false);
      if (o->theta.empty() == o->beta.empty()) {
        throw std::invalid_argument("give exactly one of --theta DEG or --beta DEG");
      }
      if (o->branch != "weak" && o->branch != "strong") {
        throw std::invalid_argument("--branch: '" + o->branch
                                    + "' is not allowed (allowed: weak, strong)");
      }
      const ref::ObliqueShock shock(parse_number(o->mach, "--mach"),
                                    parse_number(o->gamma, "--gamma"));
      const auto branch = o->branch == "weak" ? ref::ShockBranch::weak : ref::ShockBranch::strong;
      const ref::ObliqueShockState s =
          o->theta.empty()
              ? shock.state_from_beta(ref::radians(parse_number(o->beta, "--beta")))
              : shock.state_from_theta(ref::radians(parse_number(o->theta, "--theta")), branch);
      const nlohmann::json j = {{"beta_deg", ref::degrees(s.beta)},
                                {"theta_deg", ref::degrees(s.theta)},
                                {"theta_max_deg", ref::degrees(shock.theta_max())},
                                {"beta_at_theta_max_deg", ref::degrees(shock.beta_at_theta_max())},
                                {"theta_sonic_deg", ref::degrees(shock.theta_sonic())},
                                {"p2_p1", s.p2_p1},
                                {"rho2_rho1", s.rho2_rho1},
                                {"T2_T1", s.T2_T1},
                                {"mach2", s.mach2},
                                {"p02_p01", s.p02_p01}};
      return j.dump(2) + "\n";
    });
  });
}

void add_sedov(CLI::App& parent) {
  struct Options {
    std::string geometry, gamma, energy, rho0, t, format = "csv";
    Positions pos;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = parent.add_subcommand(
      "sedov", "Sedov-Taylor point blast (Kamm & Timmes 2007); planar energy is for x > 0 only");
  cmd->add_option("--geometry", o->geometry, "planar, cylindrical or spherical")->required();
  cmd->add_option("--gamma", o->gamma, "Ratio of specific heats, > 1")->required();
  cmd->add_option("--energy", o->energy, "Blast energy E, > 0")->required();
  cmd->add_option("--rho0", o->rho0, "Ambient density, > 0")->required();
  cmd->add_option("--t", o->t, "Time, > 0")->required();
  cmd->add_option("--rmax", o->pos.hi_text, "Outer end of the sampled radii");
  cmd->add_option("--points", o->pos.points, "Number of samples at cell centres, >= 1");
  cmd->add_option("--at", o->pos.at, "Sample at the radii in FILE, one per line (- = stdin)");
  cmd->add_option("--format", o->format, "csv (r,rho,u,p,e) or json")->capture_default_str();
  cmd->callback([o] {
    run_guarded("sedov", [&]() -> std::string {
      check_format(o->format, true);
      ref::SedovParameters p;
      p.geometry = ref::parse_geometry(o->geometry);
      p.gamma = parse_number(o->gamma, "--gamma");
      p.energy = parse_number(o->energy, "--energy");
      p.rho0 = parse_number(o->rho0, "--rho0");
      const double t = parse_number(o->t, "--t");
      if (!(t > 0)) throw std::invalid_argument("--t: " + o->t + " must be > 0");
      if (o->pos.at.empty() && o->pos.hi_text.empty()) {
        throw std::invalid_argument("--rmax and --points are required (or --at FILE)");
      }
      const auto rs = sample_positions(o->pos, "--rmax", "--rmax", true);
      const ref::SedovSolution solution(p);
      const auto at = [&](double r) { return solution.state(r, t); };
      if (o->format == "csv") return profile_csv("r", rs, at);
      const ref::FlowState shock = solution.shock_state(t);
      const nlohmann::json j = {{"r_shock", solution.shock_radius(t)},
                                {"alpha", solution.alpha()},
                                {"rho_shock", shock.rho},
                                {"u_shock", shock.u},
                                {"p_shock", shock.p},
                                {"samples", profile_json("r", rs, at)}};
      return j.dump(2) + "\n";
    });
  });
}

void add_noh(CLI::App& parent) {
  struct Options {
    std::string geometry, gamma, t, rho0 = "1", u0 = "-1", format = "csv";
    Positions pos;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = parent.add_subcommand("noh", "Noh implosion of a cold gas (Noh 1987)");
  cmd->add_option("--geometry", o->geometry, "planar, cylindrical or spherical")->required();
  cmd->add_option("--gamma", o->gamma, "Ratio of specific heats, > 1")->required();
  cmd->add_option("--t", o->t, "Time, >= 0")->required();
  cmd->add_option("--rmax", o->pos.hi_text, "Outer end of the sampled radii");
  cmd->add_option("--points", o->pos.points, "Number of samples at cell centres, >= 1");
  cmd->add_option("--at", o->pos.at, "Sample at the radii in FILE, one per line (- = stdin)");
  cmd->add_option("--rho0", o->rho0, "Initial density, > 0")->capture_default_str();
  cmd->add_option("--u0", o->u0, "Initial radial velocity, < 0 (inward)")->capture_default_str();
  cmd->add_option("--format", o->format, "csv (r,rho,u,p,e) or json")->capture_default_str();
  cmd->callback([o] {
    run_guarded("noh", [&]() -> std::string {
      check_format(o->format, true);
      ref::NohParameters p;
      p.geometry = ref::parse_geometry(o->geometry);
      p.gamma = parse_number(o->gamma, "--gamma");
      p.rho0 = parse_number(o->rho0, "--rho0");
      p.u0 = parse_number(o->u0, "--u0");
      const double t = parse_number(o->t, "--t");
      if (t < 0) throw std::invalid_argument("--t: " + o->t + " must be >= 0");
      if (o->pos.at.empty() && o->pos.hi_text.empty()) {
        throw std::invalid_argument("--rmax and --points are required (or --at FILE)");
      }
      const auto rs = sample_positions(o->pos, "--rmax", "--rmax", true);
      const ref::NohSolution solution(p);
      const auto at = [&](double r) { return solution.state(r, t); };
      if (o->format == "csv") return profile_csv("r", rs, at);
      const nlohmann::json j = {{"r_shock", solution.shock_radius(t)},
                                {"rho_shock", solution.shock_state().rho},
                                {"samples", profile_json("r", rs, at)}};
      return j.dump(2) + "\n";
    });
  });
}

void add_check(CLI::App& parent) {
  auto* cmd = parent.add_subcommand(
      "check", "Compare every exact solution with the tables it is published in (exit 1 on FAIL)");
  cmd->callback([] {
    const auto checks = verification::run_published_checks();
    std::fputs(verification::format_published_checks(checks).c_str(), stdout);
    bool ok = true;
    for (const auto& c : checks) ok = ok && c.pass();
    set_exit_status(ok ? 0 : 1);
  });
}

}  // namespace

void add_reference_command(CLI::App& app) {
  auto* reference = app.add_subcommand(
      "reference", "Sample an exact solution (riemann, oblique, sedov, noh) as CSV or JSON");
  reference->require_subcommand(1);
  add_riemann(*reference);
  add_oblique(*reference);
  add_sedov(*reference);
  add_noh(*reference);
  add_check(*reference);
}

}  // namespace shockbench::app
