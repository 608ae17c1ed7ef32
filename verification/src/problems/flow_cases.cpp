#include <cmath>
#include <numbers>

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/solver/kernels/kernel_type.hpp>
#include <shockbench/solver/setups/lattice.hpp>
#include <shockbench/verification/problems/flow_cases.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

// Body below the floor (and the ramp or step), walking right to left: the polyline reaches well
// past the inflow buffer and the outflow layer (body.hpp).
sv::Body wedge_body(const FlowGeometry& g) {
  const double t = std::tan(g.theta_deg * std::numbers::pi / 180.0);
  const double x_end = g.length + 1.0;
  return sv::Body{
      "ramp",
      {sv::Vec<2>(x_end, (x_end - g.x_ramp) * t), sv::Vec<2>(g.x_ramp, 0.0), sv::Vec<2>(-1.0, 0.0)},
      false};
}

sv::Body step_body(const FlowGeometry& g) {
  return sv::Body{"step",
                  {sv::Vec<2>(g.length + 1.0, g.step_height), sv::Vec<2>(g.step_x, g.step_height),
                   sv::Vec<2>(g.step_x, 0.0), sv::Vec<2>(-1.0, 0.0)},
                  false};
}

}  // namespace

bool is_flow_problem(const std::string& problem) {
  return problem == "wedge" || problem == "windtunnel_step";
}

FlowSetup flow_setup(ParameterSet& p, const sv::Scheme& scheme,
                     const sv::SimulationOptions& options, double resolution,
                     const std::string& problem) {
  FlowSetup out;
  FlowGeometry& g = out.geometry;
  const bool wedge = problem == "wedge";
  g.problem = problem;
  g.gamma = scheme.gamma;
  g.rho1 = p.number("InitialConditions", "rho", Range::positive(), 1.4);
  g.p1 = p.number("InitialConditions", "p", Range::positive(), 1.0);
  g.mach = p.number("Case", "mach", Range::above(1.0), 3.0);
  g.length = p.number("Case", "length", Range::positive(), wedge ? 2.0 : 3.0);
  g.height = p.number("Case", "height", Range::positive(), 1.0);
  if (wedge) {
    g.theta_deg = p.number("Case", "theta_deg", Range::open(0.0, 60.0), 20.0);
    g.x_ramp = p.number("Case", "x_ramp", Range::open(0.0, g.length), 0.25);
    g.bodies = {wedge_body(g)};
  } else {
    g.step_x = p.number("Case", "step_x", Range::open(0.0, g.length), 0.6);
    g.step_height = p.number("Case", "step_height", Range::open(0.0, g.height), 0.2);
    g.bodies = {step_body(g)};
  }
  g.spacing = 1.0 / resolution;
  g.h0 = scheme.eta * g.spacing;
  const double support = sv::support_of(scheme.kernel);
  const int margin_rows = int(p.integer("Case", "margin_rows", Range::closed(1, 100), 5));
  g.margin = margin_rows * g.spacing;
  if (g.margin < support * g.h0) {
    throw ParameterError(p.source_of("Case", "margin_rows")
                         + ": Case:margin_rows must give a margin >= support * h ("
                         + std::to_string(support * g.h0 / g.spacing) + " rows)");
  }

  // The lattice fills the domain and the outflow margins (outflow.hpp: up to the deletion plane).
  const double top = wedge ? g.height + g.margin : g.height;
  const sv::Vec<2> lo(0.0, 0.0), hi(g.length + g.margin, top);
  const auto lattice = sv::make_lattice<2>(sv::LatticeType::cubic, lo, hi, g.spacing);
  const double cs = std::sqrt(g.gamma * g.p1 / g.rho1);
  const double u = g.p1 / ((g.gamma - 1.0) * g.rho1);
  const double speed = g.mach * cs;
  auto& particles = out.initial.particles;
  const sv::BodyOutline body(g.bodies.front());
  for (const auto& x : lattice.positions) {
    if (body.locate(x).inside) continue;
    const std::size_t i = particles.size();
    particles.resize(i + 1);
    particles.x[i] = x;
    particles.v[i] = sv::Vec<2>(speed, 0.0);
    particles.m[i] = g.rho1 * lattice.geometry.cell_volume;
    particles.rho[i] = g.rho1;
    particles.u[i] = u;
    particles.p[i] = g.p1;
    particles.cs[i] = cs;
    particles.h[i] = g.h0;
    particles.omega[i] = 1.0;
    particles.alpha[i] = scheme.alpha;
    particles.id[i] = static_cast<std::int64_t>(i);
  }
  out.initial.gamma = g.gamma;
  out.initial.lattices = {lattice.geometry};

  sv::BoxFaces<2> walls =
      sv::BoxFaces<2>::with_axes(lo, hi, {sv::FaceKind::open, sv::FaceKind::open});
  if (!wedge) walls.faces[1][1] = sv::FaceKind::wall;  // the tunnel's roof
  out.initial.boundary = walls;
  sv::BoundarySpec<2>& b = out.boundary;
  b.box_faces = walls;
  sv::InflowSpec<2> in;
  in.lattice = lattice.geometry;
  in.axis = 0;
  in.side = 0;
  in.state = sv::InflowState{g.rho1, u, g.p1, cs, speed, scheme.alpha};
  in.eta = scheme.eta;
  in.kernel_support = support;
  // Refills come when a row reaches the face, so the buffer thins by at most a row and a step
  // between them; the reach of the lists is support (1 + skin) h.
  in.depth = support * (1.0 + options.skin) * 1.25 * g.h0 + 2.0 * g.spacing;
  in.first_id = static_cast<std::int64_t>(particles.size());
  b.inflow = in;
  // Particles that leave faster than departure_mach times their sound speed continue beyond
  // the exit as departed ghosts (outflow.hpp); the slower ones (flow along the face) get copies.
  g.departure_mach =
      p.number("Case", "departure_mach", Range::closed(-1.0, 10.0), g.departure_mach);
  auto exit = [&](int axis, double face) {
    sv::OutflowSpec<2> o;
    o.axis = axis;
    o.side = 1;
    o.face = face;
    o.margin = g.margin;
    o.row_spacing = g.spacing;
    o.departure_mach = g.departure_mach;
    return o;
  };
  b.outflows.push_back(exit(0, g.length));
  if (wedge) {
    b.outflows.push_back(exit(1, g.height));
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
    g.exit_pressure_exact = p.choice("Case", "exit_pressure", {"free", "exact"}, "free") == "exact";
    const reference::ObliqueShock os(g.mach, g.gamma);
    const double theta = g.theta_deg * std::numbers::pi / 180.0;
    if (g.exit_pressure_exact && theta < os.theta_max()) {
      const double tb = std::tan(os.beta_from_theta(theta)), x0 = g.x_ramp, p1 = g.p1;
      const double p2 = g.p1 * os.state_from_theta(theta).p2_p1;
      for (auto& o : b.outflows) {
        o.far_pressure = [=](const sv::Vec<2>& x) { return x[1] < (x[0] - x0) * tb ? p2 : p1; };
      }
    }
  }
  b.bodies = g.bodies;
  if (!wedge) {
    g.corner_fix = p.flag("Case", "corner_fix", false);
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
  }
  try {
    b.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("case " + problem + ": " + e.what());
  }
  return out;
}

}  // namespace shockbench::verification
