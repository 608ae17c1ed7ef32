#include <cmath>

#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/problems/flow/flow_cases.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {

namespace sv = shockbench::solver;

FlowGeometry read_flow_domain(ParameterSet& p, const CaseSettings& s, const std::string& problem,
                              double default_length) {
  FlowGeometry g;
  g.problem = problem;
  g.gamma = s.scheme.gamma;
  g.rho1 = p.number("InitialConditions", "rho", Range::positive(), 1.4);
  g.p1 = p.number("InitialConditions", "p", Range::positive(), 1.0);
  g.mach = p.number("Case", "mach", Range::above(1.0), 3.0);
  g.length = p.number("Case", "length", Range::positive(), default_length);
  g.height = p.number("Case", "height", Range::positive(), 1.0);
  return g;
}

void read_flow_margin(ParameterSet& p, const CaseSettings& s, FlowGeometry& g) {
  g.spacing = 1.0 / s.resolution;
  g.h0 = s.scheme.eta * g.spacing;
  const double support = sv::support_of(s.scheme.kernel);
  const int margin_rows = int(p.integer("Case", "margin_rows", Range::closed(1, 100), 5));
  g.margin = margin_rows * g.spacing;
  if (g.margin < support * g.h0) {
    throw ParameterError(p.source_of("Case", "margin_rows")
                         + ": Case:margin_rows must give a margin >= support * h ("
                         + std::to_string(support * g.h0 / g.spacing) + " rows)");
  }
  // Particles that leave faster than departure_mach times their sound speed continue beyond
  // the exit as departed ghosts (outflow.hpp); the slower ones (flow along the face) get copies.
  g.departure_mach =
      p.number("Case", "departure_mach", Range::closed(-1.0, 10.0), g.departure_mach);
}

double flow_particle_estimate(const CaseSettings& s) {
  return s.resolution * s.resolution * 16.0;
}

sv::InitialConditions<2> flow_initial_state(const FlowGeometry& g, const sv::Scheme& scheme,
                                            double top, sv::FaceKind top_face) {
  sv::InitialConditions<2> out;
  // The lattice fills the domain and the outflow margins (outflow.hpp: up to the deletion plane).
  const sv::Vec<2> lo(0.0, 0.0), hi(g.length + g.margin, top);
  const auto lattice = sv::make_lattice<2>(sv::LatticeType::cubic, lo, hi, g.spacing);
  const double cs = std::sqrt(g.gamma * g.p1 / g.rho1);
  const double u = g.p1 / ((g.gamma - 1.0) * g.rho1);
  const double speed = g.mach * cs;
  auto& particles = out.particles;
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
  out.gamma = g.gamma;
  out.lattices = {lattice.geometry};
  sv::BoxFaces<2> walls =
      sv::BoxFaces<2>::with_axes(lo, hi, {sv::FaceKind::open, sv::FaceKind::open});
  walls.faces[1][1] = top_face;
  out.boundary = walls;
  return out;
}

sv::OutflowSpec<2> flow_exit(const FlowGeometry& g, int axis, double face) {
  sv::OutflowSpec<2> o;
  o.axis = axis;
  o.side = 1;
  o.face = face;
  o.margin = g.margin;
  o.row_spacing = g.spacing;
  o.departure_mach = g.departure_mach;
  return o;
}

sv::BoundarySpec<2> flow_boundaries(const FlowGeometry& g, const CaseSettings& s,
                                    const sv::InitialConditions<2>& initial) {
  sv::BoundarySpec<2> b;
  b.box_faces = initial.boundary;
  const double cs = std::sqrt(g.gamma * g.p1 / g.rho1);
  const double u = g.p1 / ((g.gamma - 1.0) * g.rho1);
  const double speed = g.mach * cs;
  const double support = sv::support_of(s.scheme.kernel);
  sv::InflowSpec<2> in;
  in.lattice = initial.lattices.front();
  in.axis = 0;
  in.side = 0;
  in.state = sv::InflowState{g.rho1, u, g.p1, cs, speed, s.scheme.alpha};
  in.eta = s.scheme.eta;
  in.kernel_support = support;
  // Refills come when a row reaches the face, so the buffer thins by at most a row and a step
  // between them; the reach of the lists is support (1 + skin) h.
  in.depth = support * (1.0 + s.options.skin) * 1.25 * g.h0 + 2.0 * g.spacing;
  in.first_id = static_cast<std::int64_t>(initial.particles.size());
  b.inflow = in;
  b.outflows.push_back(flow_exit(g, 0, g.length));
  b.bodies = g.bodies;
  return b;
}

void validate_flow_boundaries(const sv::BoundarySpec<2>& b, const FlowGeometry& g) {
  try {
    b.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("case " + g.problem + ": " + e.what());
  }
}

void write_flow_density_grid(const std::filesystem::path& folder, const FlowGeometry& g,
                             const sv::ParticleSet<2>& particles, std::size_t n_real) {
  // 100 cells per unit length, whatever the resolution, so successive runs compare cell by cell.
  const auto nx = static_cast<std::size_t>(std::lround(100 * g.length));
  const auto ny = static_cast<std::size_t>(std::lround(100 * g.height));
  write_density_grid(folder / "density_grid.csv", density_grid(particles, n_real, g.bodies, nx, ny,
                                                               0.0, g.length, 0.0, g.height));
}

}  // namespace shockbench::verification
