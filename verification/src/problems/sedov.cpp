// The Sedov-Taylor point blast (docs/method.md sec. 4.3): energy deposited at the origin of a
// uniform cold gas, judged against Kamm & Timmes's similarity solution in r.

#include <algorithm>
#include <memory>

#include "problems/case_keys.hpp"
#include "problems/centred_problems.hpp"

#include <shockbench/reference/sedov.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/problems/any_dimension_problem.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;
namespace ref = shockbench::reference;

class Sedov final : public AnyDimensionProblem<Sedov> {
 public:
  std::string name() const override { return "sedov"; }

  double particle_estimate(ParameterSet r, const CaseSettings& s) const override {
    return centred_box_estimate(r, s, 0.5);
  }

  template <int Dim>
  sv::InitialConditions<Dim> initial_in(PreparedCase<Dim>& c) const {
    ParameterSet& p = c.parameters;
    const CaseSettings& s = c.settings;
    sv::SedovParams q;
    q.resolution = s.resolution;
    // A particle at the origin needs an odd row count, while the regularization lattice has
    // spacing 1 / resolution: transferred onto it, the uniform gas would beat against it
    // (docs/design-notes.md). Regularized runs start on that lattice itself (an even count, the
    // origin between particles).
    if (c.regularization) q.centre = sv::LatticeCentre::origin_between_particles;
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
  std::optional<ExactSolution> exact_in(const PreparedCase<Dim>& c) const {
    ParameterSet p = c.parameters;  // a copy: reading marks keys, nothing else changes
    ref::SedovParameters q;
    q.geometry = radial_geometry(Dim);
    q.gamma = c.settings.scheme.gamma;
    q.energy = p.number(kIC, "energy", Range{});
    q.rho0 = p.number(kIC, "rho0", Range{});
    q.p0 = p.number(kIC, "p0", Range{});
    // A 1D blast deposits E over both sides of x = 0; Kamm & Timmes's planar E is one side's.
    if (Dim == 1) q.energy *= 0.5;
    return ExactSolution(ref::SedovSolution(q));
  }

  std::vector<MetricFeature> metric_features(const ExactSolution& exact, double t,
                                             const MetricsSpec&) const override {
    return {{"the shock", exact.jump_positions(t).back()}};
  }

  // The shock radius (the peak of the binned radial density) and the peak density.
  nlohmann::json metrics(const SampledExact& s, const ExactSolution& exact, double t,
                         const MetricsSpec& spec) const override {
    nlohmann::json m = nlohmann::json::object();
    const double r_exact = exact.jump_positions(t).back();
    // The peak is sought out to 1.2 times the exact radius even past the norms' window, so a
    // blast that has outrun the window is still found (the window bounds the norms only).
    const double r_max = std::min(std::max(spec.window_hi, 1.2 * r_exact),
                                  *std::max_element(s.coordinate.begin(), s.coordinate.end()));
    const BinnedProfile b = bin_profile(s.coordinate, s.sph_rho, 0.0, r_max, spec.bins);
    std::size_t peak = 0;
    for (std::size_t k = 1; k < b.mean.size(); ++k) {
      if (b.count[k] > 0 && b.mean[k] > b.mean[peak]) peak = k;
    }
    double r_peak = b.centre[peak];
    if (peak > 0 && peak + 1 < b.mean.size() && b.count[peak - 1] && b.count[peak + 1]) {
      // Vertex of the parabola through the peak bin and its neighbours.
      const double ym = b.mean[peak - 1], y0 = b.mean[peak], yp = b.mean[peak + 1];
      const double denom = ym - 2 * y0 + yp;
      if (denom < 0) r_peak += 0.5 * (ym - yp) / denom * (b.centre[1] - b.centre[0]);
    }
    m["shock_radius"] = r_peak;
    m["shock_radius_exact"] = r_exact;
    m["shock_radius_error"] = (r_peak - r_exact) / r_exact;
    m["peak_density"] = b.mean[peak];
    m["peak_density_exact"] = exact.at(r_exact, t).rho;
    m["bins"] = spec.bins;
    return m;
  }
};

}  // namespace

std::shared_ptr<const Problem> sedov_problem() {
  return std::make_shared<Sedov>();
}

}  // namespace shockbench::verification
