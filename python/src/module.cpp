// The `shockbench` Python module: the exact solutions of shockbench_reference as functions that
// return dicts with the keys of `shockbench reference ... --format json`, the samples as numpy
// arrays of the shape of the positions given; and judge (judge.cpp).

#include <cmath>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "judge.hpp"
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <shockbench/reference/noh.hpp>
#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/reference/riemann.hpp>
#include <shockbench/reference/sedov.hpp>

namespace py = pybind11;
namespace ref = shockbench::reference;

namespace {

using shockbench::python::Checker;
using shockbench::python::number;
using shockbench::python::Positions;

// A new float64 array of the shape of `like`.
py::array_t<double> array_like(const Positions& like) {
  return py::array_t<double>(std::vector<py::ssize_t>(like.shape(), like.shape() + like.ndim()));
}

// The samples dict: the positions (a copy) under `coordinate`, then rho, u, p, e, as the CLI's
// JSON samples name them.
template <typename At>
py::dict sample(const char* coordinate, const Positions& xs, At&& at) {
  auto x = array_like(xs), rho = array_like(xs), u = array_like(xs), p = array_like(xs),
       e = array_like(xs);
  const auto n = static_cast<std::size_t>(xs.size());
  std::memcpy(x.mutable_data(), xs.data(), n * sizeof(double));
  std::vector<ref::FlowState> states(n);
  at(std::span<const double>(xs.data(), n), std::span<ref::FlowState>(states));
  double *r_out = rho.mutable_data(), *u_out = u.mutable_data(), *p_out = p.mutable_data(),
         *e_out = e.mutable_data();
  for (std::size_t i = 0; i < n; ++i) {
    r_out[i] = states[i].rho;
    u_out[i] = states[i].u;
    p_out[i] = states[i].p;
    e_out[i] = states[i].e;
  }
  py::dict samples;
  samples[coordinate] = x;
  samples["rho"] = rho;
  samples["u"] = u;
  samples["p"] = p;
  samples["e"] = e;
  return samples;
}

ref::PrimitiveState primitive(const Checker& check, const char* side,
                              const std::vector<double>& values) {
  if (values.size() != 3) {
    check.fail(side, std::to_string(values.size()) + " values", "3 values (rho, u, p)");
  }
  const std::string name(side);
  check.require(std::isfinite(values[0]) && values[0] >= 0.0, name + "[0] (rho)", values[0],
                "finite, >= 0");
  check.require(std::isfinite(values[1]), name + "[1] (u)", values[1], "finite");
  check.require(std::isfinite(values[2]) && values[2] >= 0.0, name + "[2] (p)", values[2],
                "finite, >= 0");
  check.require(values[0] > 0.0 || values[2] == 0.0, name + "[2] (p)", values[2],
                "0 when " + name + "[0] (rho) = 0, vacuum");
  return {values[0], values[1], values[2]};
}

py::dict riemann(double gamma, const std::vector<double>& left, const std::vector<double>& right,
                 double x0, double t, const Positions& x) {
  const Checker check{"riemann"};
  check.gamma(gamma);
  ref::RiemannProblem problem{gamma, primitive(check, "left", left),
                              primitive(check, "right", right), x0};
  check.require(std::isfinite(x0), "x0", x0, "finite");
  check.require(problem.left.rho > 0.0 || problem.right.rho > 0.0, "right[0] (rho)",
                problem.right.rho, "> 0 when left[0] (rho) = 0: at most one side vacuum");
  check.time(t, true);
  check.positions(x, "x", false);
  const ref::RiemannSolution solution(problem);
  py::dict out;
  out["p_star"] = solution.p_star();
  out["u_star"] = solution.u_star();
  out["rho_star_left"] = solution.rho_star_left();
  out["rho_star_right"] = solution.rho_star_right();
  out["left_wave"] = std::string(ref::to_string(solution.left_wave()));
  out["right_wave"] = std::string(ref::to_string(solution.right_wave()));
  out["vacuum"] = solution.vacuum();
  out["samples"] = sample("x", x, [&](std::span<const double> xs, std::span<ref::FlowState> s) {
    for (std::size_t i = 0; i < xs.size(); ++i) s[i] = solution.state(xs[i], t);
  });
  return out;
}

py::dict oblique(double mach, std::optional<double> theta_deg, std::optional<double> beta_deg,
                 double gamma, const std::string& branch) {
  const Checker check{"oblique"};
  check.require(mach > 1.0 && mach <= 1e100, "mach", mach, "> 1, <= 1e100");
  check.gamma(gamma);
  if (theta_deg.has_value() == beta_deg.has_value()) {
    check.fail("theta_deg, beta_deg", theta_deg ? "both given" : "neither given",
               "exactly one of them");
  }
  if (branch != "weak" && branch != "strong")
    check.fail("branch", "'" + branch + "'", "'weak', 'strong'");
  const ref::ObliqueShock shock(mach, gamma);
  const double theta_max_deg = ref::degrees(shock.theta_max());
  ref::ObliqueShockState s;
  if (theta_deg) {
    check.require(std::isfinite(*theta_deg) && *theta_deg >= 0.0 && *theta_deg <= theta_max_deg,
                  "theta_deg", *theta_deg,
                  "0 to theta_max_deg = " + number(theta_max_deg) + " for mach = " + number(mach)
                      + ", gamma = " + number(gamma) + "; beyond it the shock is detached");
    s = shock.state_from_theta(ref::radians(*theta_deg), branch == "weak"
                                                             ? ref::ShockBranch::weak
                                                             : ref::ShockBranch::strong);
  } else {
    // The library allows a rounding's slack at both ends; the range here is the one it names.
    const double mu_deg = ref::degrees(std::asin(1.0 / mach));
    check.require(std::isfinite(*beta_deg) && *beta_deg >= mu_deg * (1.0 - 1e-12)
                      && *beta_deg <= 90.0 * (1.0 + 1e-12),
                  "beta_deg", *beta_deg,
                  "the Mach angle " + number(mu_deg) + " to 90 for mach = " + number(mach));
    s = shock.state_from_beta(ref::radians(*beta_deg));
  }
  py::dict out;
  out["beta_deg"] = ref::degrees(s.beta);
  out["theta_deg"] = ref::degrees(s.theta);
  out["theta_max_deg"] = theta_max_deg;
  out["beta_at_theta_max_deg"] = ref::degrees(shock.beta_at_theta_max());
  out["theta_sonic_deg"] = ref::degrees(shock.theta_sonic());
  out["p2_p1"] = s.p2_p1;
  out["rho2_rho1"] = s.rho2_rho1;
  out["T2_T1"] = s.T2_T1;
  out["mach2"] = s.mach2;
  out["p02_p01"] = s.p02_p01;
  return out;
}

py::dict sedov(const std::string& geometry, double gamma, double energy, double rho0, double t,
               const Positions& r) {
  const Checker check{"sedov"};
  ref::SedovParameters parameters;
  parameters.geometry = check.geometry(geometry);
  check.gamma(gamma);
  check.positive("energy", energy);
  check.positive("rho0", rho0);
  check.time(t, false);
  check.positions(r, "r", true);
  parameters.gamma = gamma;
  parameters.energy = energy;
  parameters.rho0 = rho0;
  const ref::SedovSolution solution(parameters);
  const ref::FlowState shock = solution.shock_state(t);
  py::dict out;
  out["r_shock"] = solution.shock_radius(t);
  out["alpha"] = solution.alpha();
  out["rho_shock"] = shock.rho;
  out["u_shock"] = shock.u;
  out["p_shock"] = shock.p;
  out["samples"] = sample("r", r, [&](std::span<const double> rs, std::span<ref::FlowState> s) {
    solution.sample(rs, t, s);
  });
  return out;
}

py::dict noh(const std::string& geometry, double gamma, double t, const Positions& r, double rho0,
             double u0) {
  const Checker check{"noh"};
  ref::NohParameters parameters;
  parameters.geometry = check.geometry(geometry);
  check.gamma(gamma);
  check.time(t, true);
  check.positions(r, "r", true);
  check.positive("rho0", rho0);
  check.require(std::isfinite(u0) && u0 < 0.0, "u0", u0, "finite, < 0: inward");
  parameters.gamma = gamma;
  parameters.rho0 = rho0;
  parameters.u0 = u0;
  const ref::NohSolution solution(parameters);
  py::dict out;
  out["r_shock"] = solution.shock_radius(t);
  out["rho_shock"] = solution.shock_state().rho;
  out["samples"] = sample("r", r, [&](std::span<const double> rs, std::span<ref::FlowState> s) {
    for (std::size_t i = 0; i < rs.size(); ++i) s[i] = solution.state(rs[i], t);
  });
  return out;
}

}  // namespace

PYBIND11_MODULE(shockbench, m) {
  m.doc() =
      "ShockBench's exact solutions (Riemann, oblique shock, Sedov-Taylor, Noh) and its judge. "
      "Each solution returns a dict with the keys of `shockbench reference ... --format json`; "
      "'samples' holds numpy arrays of the shape of the positions given. judge returns the rows "
      "of `shockbench judge`'s errors.json and its metrics. Bad arguments raise ValueError naming "
      "the argument and the allowed range; a bad snapshot, the program's one-line message.";
  m.attr("__version__") = SHOCKBENCH_VERSION;
  m.def("riemann", &riemann, py::kw_only(), py::arg("gamma"), py::arg("left"), py::arg("right"),
        py::arg("x0"), py::arg("t"), py::arg("x"),
        "Exact Riemann problem of the 1D Euler equations (Toro 2009, ch. 4). left and right are "
        "(rho, u, p); x the positions. Keys: p_star, u_star, rho_star_left, rho_star_right, "
        "left_wave, right_wave, vacuum, samples (x, rho, u, p, e).");
  m.def("oblique", &oblique, py::kw_only(), py::arg("mach"), py::arg("theta_deg") = py::none(),
        py::arg("beta_deg") = py::none(), py::arg("gamma") = 1.4, py::arg("branch") = "weak",
        "Oblique shock of a perfect gas, theta-beta-M (NACA Report 1135): give exactly one of "
        "theta_deg (deflection, with branch 'weak' or 'strong') and beta_deg (shock angle). "
        "Keys: beta_deg, theta_deg, theta_max_deg, beta_at_theta_max_deg, theta_sonic_deg, "
        "p2_p1, rho2_rho1, T2_T1, mach2, p02_p01.");
  m.def("sedov", &sedov, py::kw_only(), py::arg("geometry"), py::arg("gamma"), py::arg("energy"),
        py::arg("rho0"), py::arg("t"), py::arg("r"),
        "Sedov-Taylor point blast (Kamm & Timmes 2007), E = alpha rho0 r_s^(j+2) / t^2 (planar: "
        "the energy of x > 0). geometry is 'planar', 'cylindrical' or 'spherical'. Keys: "
        "r_shock, alpha, rho_shock, u_shock, p_shock, samples (r, rho, u, p, e).");
  m.def("noh", &noh, py::kw_only(), py::arg("geometry"), py::arg("gamma"), py::arg("t"),
        py::arg("r"), py::arg("rho0") = 1.0, py::arg("u0") = -1.0,
        "Noh implosion of a cold gas (Noh 1987); u0 is the inflow's radial velocity (< 0). Keys: "
        "r_shock, rho_shock, samples (r, rho, u, p, e).");
  shockbench::python::define_judge(m);
}
