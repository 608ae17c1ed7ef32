// Steady supersonic flow over a ramp (docs/method.md sec. 4.2): the attached oblique shock's
// angle and plateau against the theta-beta-M relation (wedge_metrics.hpp). Shared flow set-up:
// flow_cases.hpp. Exits on the right and at the top.
//
// Case keys of its own: theta_deg (20), x_ramp (0.25), length (2), exit_pressure (free | exact:
// subsonic departures take the exact solution's pressure, the far field).

#include <cmath>
#include <memory>
#include <numbers>

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/problems/flow/flow_cases.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

// Body below the floor and the ramp, walking right to left: the polyline reaches well past the
// inflow buffer and the outflow layer (body.hpp).
sv::Body ramp_body(const FlowGeometry& g) {
  const double t = std::tan(g.theta_deg * std::numbers::pi / 180.0);
  const double x_end = g.length + 1.0;
  return sv::Body{
      "ramp",
      {sv::Vec<2>(x_end, (x_end - g.x_ramp) * t), sv::Vec<2>(g.x_ramp, 0.0), sv::Vec<2>(-1.0, 0.0)},
      false};
}

class Wedge final : public Problem {
 public:
  using Problem::boundaries;
  using Problem::initial_state;
  using Problem::particle_metrics;

  std::string name() const override { return "wedge"; }
  std::vector<int> dimensions() const override { return {2}; }

  double particle_estimate(ParameterSet, const CaseSettings& s) const override {
    return flow_particle_estimate(s);
  }

  sv::InitialConditions<2> initial_state(PreparedCase<2>& c) const override {
    const FlowGeometry g = geometry(c.parameters, c.settings);
    return flow_initial_state(g, c.settings.scheme, g.height + g.margin, sv::FaceKind::open);
  }

  sv::BoundarySpec<2> boundaries(PreparedCase<2>& c) const override {
    ParameterSet p = c.parameters;  // a copy: initial_state read the geometry's keys
    const FlowGeometry g = geometry(p, c.settings);
    sv::BoundarySpec<2> b = flow_boundaries(g, c.settings, c.initial);
    b.outflows.push_back(flow_exit(g, 1, g.height));
    // Where the ramp crosses the top exit inside the domain (theta > 30.7 deg for the defaults)
    // the top layer's copies move along the ramp, so that the fluid along it continues beyond
    // the exit plane (outflow.hpp, slope). Where it crosses the right exit no slope is needed:
    // copies shifted along +x only overlap the ramp there, and accept() drops those.
    const double t = std::tan(g.theta_deg * std::numbers::pi / 180.0);
    const double x_top = g.x_ramp + (g.height + g.margin) / t;  // the ramp at the top plane
    if (x_top < g.length + g.margin) b.outflows[1].slope[0] = 1.0 / t;
    // exit_pressure: exact gives a subsonic departure the pressure of the exact solution where
    // it leaves (p1 ahead of the exact shock line, p2 behind it): the far field of the
    // unbounded problem. Past theta_max there is none, and the exits stay free.
    const reference::ObliqueShock os(g.mach, g.gamma);
    const double theta = g.theta_deg * std::numbers::pi / 180.0;
    if (g.exit_pressure_exact && theta < os.theta_max()) {
      const double tb = std::tan(os.beta_from_theta(theta)), x0 = g.x_ramp, p1 = g.p1;
      const double p2 = g.p1 * os.state_from_theta(theta).p2_p1;
      for (auto& o : b.outflows) {
        o.far_pressure = [=](const sv::Vec<2>& x) { return x[1] < (x[0] - x0) * tb ? p2 : p1; };
      }
    }
    validate_flow_boundaries(b, g);
    return b;
  }

  nlohmann::json particle_metrics(const PreparedCase<2>& c, const sv::ParticleSet<2>& particles,
                                  std::size_t n_real,
                                  const std::filesystem::path& folder) const override {
    ParameterSet p = c.parameters;  // a copy: reading marks keys, nothing else changes
    const FlowGeometry g = geometry(p, c.settings);
    nlohmann::json m = wedge_metrics(g, particles, n_real);
    write_flow_density_grid(folder, g, particles, n_real);
    return m;
  }

 private:
  // From the case's keys; initial_state reads them here first, the other steps from a copy.
  FlowGeometry geometry(ParameterSet& p, const CaseSettings& s) const {
    FlowGeometry g = read_flow_domain(p, s, name(), 2.0);
    g.theta_deg = p.number("Case", "theta_deg", Range::open(0.0, 60.0), 20.0);
    g.x_ramp = p.number("Case", "x_ramp", Range::open(0.0, g.length), 0.25);
    g.bodies = {ramp_body(g)};
    read_flow_margin(p, s, g);
    g.exit_pressure_exact = p.choice("Case", "exit_pressure", {"free", "exact"}, "free") == "exact";
    return g;
  }
};

}  // namespace

std::shared_ptr<const Problem> wedge_problem() {
  return std::make_shared<Wedge>();
}

}  // namespace shockbench::verification
