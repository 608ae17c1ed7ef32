#include <cmath>
#include <cstdio>

#include <shockbench/reference/noh.hpp>
#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/reference/riemann.hpp>
#include <shockbench/reference/sedov.hpp>
#include <shockbench/verification/gates/published_checks.hpp>

namespace shockbench::verification {
namespace {

namespace ref = shockbench::reference;

// Half a unit in the last printed decimal of `printed` ("0.57506" -> 5e-6), relative.
double printed_rounding(const std::string& printed, double value) {
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : int(printed.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals) / std::abs(value);
}

// A row with the published value as printed; its rounding is the tolerance unless one is given.
void add(std::vector<PublishedCheck>& out, std::string solution, std::string quantity,
         std::string source, const std::string& printed, double computed, double tolerance = 0.0,
         std::string note = {}) {
  const double published = std::stod(printed);
  PublishedCheck c{std::move(solution),
                   std::move(quantity),
                   std::move(source),
                   published,
                   computed,
                   tolerance > 0 ? tolerance : printed_rounding(printed, published),
                   std::move(note)};
  out.push_back(std::move(c));
}

void riemann_checks(std::vector<PublishedCheck>& out) {
  // Toro (2009) Table 4.1 (data, gamma = 1.4) and Table 4.3 (exact star states, as printed).
  struct Test {
    ref::PrimitiveState l, r;
    const char *p, *u, *rl, *rr;
  };
  const Test tests[] = {
      {{1, 0, 1}, {0.125, 0, 0.1}, "0.30313", "0.92745", "0.42632", "0.26557"},
      {{1, -2, 0.4}, {1, 2, 0.4}, "0.00189", "0", "0.02185", "0.02185"},
      {{1, 0, 1000}, {1, 0, 0.01}, "460.894", "19.5975", "0.57506", "5.99924"},
      {{1, 0, 0.01}, {1, 0, 100}, "46.0950", "-6.19633", "5.99242", "0.57511"},
      {{5.99924, 19.5975, 460.894},
       {5.99242, -6.19633, 46.0950},
       "1691.64",
       "8.68975",
       "14.2823",
       "31.0426"},
  };
  const char* source = "Toro 2009, Table 4.3";
  for (int k = 0; k < 5; ++k) {
    const Test& t = tests[k];
    const ref::RiemannSolution s({1.4, t.l, t.r, 0.0});
    const std::string name = "Toro test " + std::to_string(k + 1);
    // Test 5 is printed from a solver stopped at 1e-6: the converged p* differs by 4e-6.
    const double tol = k == 4 ? 5e-6 : 0.0;
    const std::string note = k == 4 ? "Toro's test 5 values are rounded from a 1e-6 iteration" : "";
    add(out, "riemann", name + " p*", source, t.p, s.p_star(), tol, note);
    if (std::string(t.u) != "0")
      add(out, "riemann", name + " u*", source, t.u, s.u_star(), tol, note);
    add(out, "riemann", name + " rho*L", source, t.rl, s.rho_star_left(), tol, note);
    add(out, "riemann", name + " rho*R", source, t.rr, s.rho_star_right(), tol, note);
  }
}

void shock_checks(std::vector<PublishedCheck>& out) {
  // NACA Report 1135 (1953), Table I, normal shocks in air (gamma = 1.4).
  const char* table = "NACA 1135 Table I";
  const auto m2 = ref::normal_shock(2.0), m3 = ref::normal_shock(3.0);
  add(out, "normal-shock", "M=2 p2/p1", table, "4.500", m2.p2_p1);
  add(out, "normal-shock", "M=2 rho2/rho1", table, "2.667", m2.rho2_rho1);
  add(out, "normal-shock", "M=2 M2", table, "0.5774", m2.mach2);
  add(out, "normal-shock", "M=2 p02/p01", table, "0.7209", m2.p02_p01);
  add(out, "normal-shock", "M=3 p2/p1", table, "10.33", m3.p2_p1);
  add(out, "normal-shock", "M=3 rho2/rho1", table, "3.857", m3.rho2_rho1);
  add(out, "normal-shock", "M=3 M2", table, "0.4752", m3.mach2);
  add(out, "normal-shock", "M=3 pitot p02/p1", table, "12.06", ref::rayleigh_pitot_ratio(3.0));
  // Oblique shocks: theta-beta-M values quoted to 0.01 deg (NACA 1135 chart 2, as tabulated in
  // Anderson, Modern Compressible Flow); the printed rounding, 0.005 deg, is the tolerance.
  const ref::ObliqueShock s3(3.0), s2(2.0);
  add(out, "oblique", "M=3 theta=20 beta (deg)", "NACA 1135 chart 2", "37.76",
      ref::degrees(s3.beta_from_theta(ref::radians(20))));
  add(out, "oblique", "M=2 theta=10 beta (deg)", "NACA 1135 chart 2", "39.31",
      ref::degrees(s2.beta_from_theta(ref::radians(10))));
  add(out, "oblique", "M=2 theta_max (deg)", "NACA 1135 chart 2", "22.97",
      ref::degrees(s2.theta_max()));
}

void blast_checks(std::vector<PublishedCheck>& out) {
  // Kamm & Timmes (2007), LA-UR-07-2849: the standard test (gamma = 1.4, rho0 = 1, t = 1).
  const char* table = "Kamm & Timmes 2007, Table 5";
  const ref::SedovSolution sph({ref::Geometry::spherical, 1.4, 0.851072, 1.0, 0.0});
  add(out, "sedov", "spherical E=0.851072 r_s(1)", table, "1.0", sph.shock_radius(1.0), 1e-6);
  const auto s = sph.shock_state(1.0);
  add(out, "sedov", "spherical rho2", table, "6.00000", s.rho);
  add(out, "sedov", "spherical u2", table, "0.333334", s.u, 1e-5,
      "K&T's own radius is 1.0000028 (their alpha); it shows in the 6th digit");
  add(out, "sedov", "spherical p2", table, "0.133334", s.p, 1e-5,
      "K&T's own radius is 1.0000028 (their alpha); it shows in the 6th digit");
  // Noh (1987): gamma = 5/3, |u0| = 1: shock speed 1/3, post-shock density 4, 16, 64.
  const char* noh = "Noh 1987, JCP 72:78";
  const double rho_expected[] = {4.0, 16.0, 64.0};
  const ref::Geometry geometries[] = {ref::Geometry::planar, ref::Geometry::cylindrical,
                                      ref::Geometry::spherical};
  for (int k = 0; k < 3; ++k) {
    const ref::NohSolution n({geometries[k], 5.0 / 3.0, 1.0, -1.0, 0.0});
    add(out, "noh", std::string(ref::to_string(geometries[k])) + " rho2", noh,
        std::to_string(int(rho_expected[k])), n.shock_state().rho, 1e-12);
    if (k == 0) add(out, "noh", "shock radius t=0.6", noh, "0.2", n.shock_radius(0.6), 1e-12);
  }
}

}  // namespace

double PublishedCheck::relative_error() const {
  return std::abs(computed - published) / std::abs(published);
}

std::vector<PublishedCheck> run_published_checks() {
  std::vector<PublishedCheck> out;
  riemann_checks(out);
  shock_checks(out);
  blast_checks(out);
  return out;
}

std::string format_published_checks(const std::vector<PublishedCheck>& checks) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-13s %-31s %13s %13s %9s %9s  %s\n", "solution", "quantity",
                "published", "computed", "rel.err", "tol", "result");
  out += line;
  std::size_t failed = 0;
  for (const auto& c : checks) {
    std::snprintf(line, sizeof line, "%-13s %-31s %13.7g %13.7g %9.2e %9.2e  %s\n",
                  c.solution.c_str(), c.quantity.c_str(), c.published, c.computed,
                  c.relative_error(), c.tolerance, c.pass() ? "PASS" : "FAIL");
    out += line;
    if (!c.pass()) ++failed;
  }
  std::snprintf(line, sizeof line, "%zu checks against published values: %zu passed, %zu failed\n",
                checks.size(), checks.size() - failed, failed);
  out += line;
  return out;
}

}  // namespace shockbench::verification
