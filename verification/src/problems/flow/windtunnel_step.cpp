// The Mach 3 wind tunnel with a forward-facing step (docs/method.md sec. 4.1, Woodward & Colella
// 1984): the pitot pressure at the step, the bow shock's stand-off, the Mach stem and the
// reflected shocks (windtunnel_metrics.hpp). Shared flow set-up: flow_cases.hpp. A wall roof, an
// exit on the right.
//
// Case keys of its own: step_x (0.6), step_height (0.2), length (3), corner_fix (false),
// corner_fix_mode (density | internal_energy), corner_fix_radius (1.5, in smoothing lengths),
// corner_fix_entropy (normal_shock: the entropy behind the normal shock, that of the gas arriving
// at the corner; inflow: the free stream's).

#include <cmath>
#include <memory>

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/problems/flow/flow_cases.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

// Body below the floor and the step, walking right to left: the polyline reaches well past the
// inflow buffer and the outflow layer (body.hpp).
sv::Body step_body(const FlowGeometry& g) {
  return sv::Body{"step",
                  {sv::Vec<2>(g.length + 1.0, g.step_height), sv::Vec<2>(g.step_x, g.step_height),
                   sv::Vec<2>(g.step_x, 0.0), sv::Vec<2>(-1.0, 0.0)},
                  false};
}

class WindtunnelStep final : public Problem {
 public:
  using Problem::boundaries;
  using Problem::initial_state;
  using Problem::particle_metrics;

  std::string name() const override { return "windtunnel_step"; }
  std::vector<int> dimensions() const override { return {2}; }

  double particle_estimate(ParameterSet, const CaseSettings& s) const override {
    return flow_particle_estimate(s);
  }

  sv::InitialConditions<2> initial_state(PreparedCase<2>& c) const override {
    const FlowGeometry g = geometry(c.parameters, c.settings);
    return flow_initial_state(g, c.settings.scheme, g.height, sv::FaceKind::wall);
  }

  sv::BoundarySpec<2> boundaries(PreparedCase<2>& c) const override {
    ParameterSet& p = c.parameters;
    ParameterSet copy = p;  // initial_state read the geometry's keys
    const FlowGeometry g = geometry(copy, c.settings);
    sv::BoundarySpec<2> b = flow_boundaries(g, c.settings, c.initial);
    b.corner_fix.options.enabled = g.corner_fix;
    b.corner_fix.options.radius = p.number("Case", "corner_fix_radius", Range::positive(), 1.5);
    b.corner_fix.options.mode =
        p.choice("Case", "corner_fix_mode", {"density", "internal_energy"}, "density") == "density"
            ? sv::CornerFixMode::density
            : sv::CornerFixMode::internal_energy;
    b.corner_fix.corners = {sv::Vec<2>(g.step_x, g.step_height)};
    // W&C reset to the entropy of the zone upstream of the corner: gas that crossed the normal
    // part of the bow shock (normal_shock), or, literally the inflow's (inflow).
    const double a1 = sv::entropy_function(g.p1, g.rho1, g.gamma);
    const auto ns = reference::normal_shock(g.mach, g.gamma);
    b.corner_fix.reference_entropy =
        p.choice("Case", "corner_fix_entropy", {"normal_shock", "inflow"}, "normal_shock")
                == "normal_shock"
            ? a1 * ns.p2_p1 / std::pow(ns.rho2_rho1, g.gamma)
            : a1;
    validate_flow_boundaries(b, g);
    return b;
  }

  nlohmann::json particle_metrics(const PreparedCase<2>& c, const sv::ParticleSet<2>& particles,
                                  std::size_t n_real,
                                  const std::filesystem::path& folder) const override {
    ParameterSet p = c.parameters;  // a copy: reading marks keys, nothing else changes
    const FlowGeometry g = geometry(p, c.settings);
    nlohmann::json m = windtunnel_metrics(g, particles, n_real);
    write_flow_density_grid(folder, g, particles, n_real);
    return m;
  }

 private:
  // From the case's keys; initial_state reads them here first, the other steps from a copy.
  FlowGeometry geometry(ParameterSet& p, const CaseSettings& s) const {
    FlowGeometry g = read_flow_domain(p, s, name(), 3.0);
    g.step_x = p.number("Case", "step_x", Range::open(0.0, g.length), 0.6);
    g.step_height = p.number("Case", "step_height", Range::open(0.0, g.height), 0.2);
    g.bodies = {step_body(g)};
    read_flow_margin(p, s, g);
    g.corner_fix = p.flag("Case", "corner_fix", false);
    return g;
  }
};

}  // namespace

std::shared_ptr<const Problem> windtunnel_step_problem() {
  return std::make_shared<WindtunnelStep>();
}

}  // namespace shockbench::verification
