// The Sod shock tube (docs/method.md sec. 4.4): two states at rest either side of a diaphragm,
// judged against the exact Riemann solution along x.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>

#include "problems/case_keys.hpp"

#include <shockbench/reference/riemann.hpp>
#include <shockbench/solver/setups/lattice_density.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/norms/contact_width.hpp>
#include <shockbench/verification/norms/star_state.hpp>
#include <shockbench/verification/problems/any_dimension_problem.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;
namespace ref = shockbench::reference;

constexpr long long kTransverseRows = 6;  // the tube's right-side rows when a case gives none

class Sod final : public AnyDimensionProblem<Sod> {
 public:
  std::string name() const override { return "sod"; }

  double particle_estimate(ParameterSet r, const CaseSettings& s) const override {
    const double length =
        r.number(kIC, "x_max", Range{}, 0.5) - r.number(kIC, "x_min", Range{}, -0.5);
    const double ratio =
        r.number(kIC, "rho_left", Range{}, 1.0) / r.number(kIC, "rho_right", Range{}, 1.0);
    const double rows = r.number(kIC, "transverse_rows", Range{}, double(kTransverseRows));
    const double across = rows * std::pow(std::abs(ratio), 1.0 / s.dim) + 2.0;
    return std::abs(length) * s.resolution * std::pow(across, s.dim - 1);
  }

  template <int Dim>
  sv::InitialConditions<Dim> initial_in(PreparedCase<Dim>& c) const {
    ParameterSet& p = c.parameters;
    const CaseSettings& s = c.settings;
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
  std::optional<ExactSolution> exact_in(const PreparedCase<Dim>& c) const {
    ParameterSet p = c.parameters;  // a copy: reading marks keys, nothing else changes
    ref::RiemannProblem r;
    r.gamma = c.settings.scheme.gamma;
    r.left = {p.number(kIC, "rho_left", Range{}), p.number(kIC, "v_left", Range{}),
              p.number(kIC, "p_left", Range{})};
    r.right = {p.number(kIC, "rho_right", Range{}), p.number(kIC, "v_right", Range{}),
               p.number(kIC, "p_right", Range{})};
    r.x0 = p.number(kIC, "x_diaphragm", Range{});
    return ExactSolution(ref::RiemannSolution(r));
  }

  // What the metrics along x read: the star state lies between the contact and the left wave's
  // end next to it, the contact's width is taken between the contact's neighbours, and the
  // shock's position is that of the first shock right of the contact.
  std::vector<MetricFeature> metric_features(const ExactSolution& exact, double t,
                                             const MetricsSpec& spec) const override {
    if (spec.profile != ProfileCoordinate::x) return {};
    const auto jumps = exact.jumps(t);
    const auto contact = std::find_if(jumps.begin(), jumps.end(), [](const ref::Jump& j) {
      return j.kind == ref::JumpKind::contact;
    });
    if (contact == jumps.end()) return {};
    const auto shock = std::find_if(
        contact, jumps.end(), [](const ref::Jump& j) { return j.kind == ref::JumpKind::shock; });
    std::vector<const ref::Jump*> used;
    if (contact != jumps.begin()) used.push_back(&*std::prev(contact));
    used.push_back(&*contact);
    if (std::next(contact) != jumps.end()) used.push_back(&*std::next(contact));
    if (shock != jumps.end() && shock != std::next(contact)) used.push_back(&*shock);
    std::vector<MetricFeature> features;
    for (const ref::Jump* j : used) {
      std::string kind(ref::to_string(j->kind));
      std::replace(kind.begin(), kind.end(), '_', ' ');
      features.push_back({"the " + kind, j->position});
    }
    return features;
  }

  // The exact jumps; along x also the contact's width, the star state and the shock's position.
  nlohmann::json metrics(const SampledExact& s, const ExactSolution& exact, double t,
                         const MetricsSpec& spec) const override {
    nlohmann::json m = nlohmann::json::object();
    m["jump_positions_exact"] = exact.jump_positions(t);
    if (spec.profile != ProfileCoordinate::x) return m;
    const ContactWidth c = contact_width(s.coordinate, s.sph_rho, s.h, exact.jumps(t));
    m["contact_width"] = c.width;  // x(10%) - x(90%) of the density jump
    m["contact_width_h"] = c.mean_h > 0 ? c.width / c.mean_h : 0.0;  // in smoothing lengths
    m["contact_centre_offset"] = c.centre - c.x_exact;
    const StarState star =
        star_state(s.coordinate, s.sph_rho, s.sph_p, s.sph_u, s.h, exact.jumps(t), t);
    m["star_density"] = star.rho;
    m["star_density_error"] = (star.rho - star.rho_exact) / star.rho_exact;
    m["star_pressure"] = star.p;
    m["star_pressure_error"] = (star.p - star.p_exact) / star.p_exact;
    m["star_velocity"] = star.u;
    m["star_velocity_error"] =
        star.u_exact != 0.0 ? (star.u - star.u_exact) / star.u_exact : star.u - star.u_exact;
    m["star_window"] = {star.window_lo, star.window_hi};
    m["star_particles"] = star.particles;
    m["shock_position"] = star.shock;
    m["shock_position_exact"] = star.shock_exact;
    // Relative to the distance the shock has travelled: 0.02 is a shock 2% late or early.
    m["shock_position_error"] = (star.shock - star.shock_exact) / star.shock_travel;
    return m;
  }
};

}  // namespace

std::shared_ptr<const Problem> sod_problem() {
  return std::make_shared<Sod>();
}

}  // namespace shockbench::verification
