// The Noh implosion (docs/method.md sec. 4.3): cold gas streaming at the origin, judged against
// Noh's solution in r.

#include <memory>
#include <numeric>

#include "problems/case_keys.hpp"
#include "problems/centred_problems.hpp"

#include <shockbench/reference/noh.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/problems/any_dimension_problem.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;
namespace ref = shockbench::reference;

class Noh final : public AnyDimensionProblem<Noh> {
 public:
  std::string name() const override { return "noh"; }

  double particle_estimate(ParameterSet r, const CaseSettings& s) const override {
    return centred_box_estimate(r, s, 1.0);
  }

  template <int Dim>
  sv::InitialConditions<Dim> initial_in(PreparedCase<Dim>& c) const {
    ParameterSet& p = c.parameters;
    const CaseSettings& s = c.settings;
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

  template <int Dim>
  std::optional<ExactSolution> exact_in(const PreparedCase<Dim>& c) const {
    ParameterSet p = c.parameters;  // a copy: reading marks keys, nothing else changes
    ref::NohParameters q;
    q.geometry = radial_geometry(Dim);
    q.gamma = c.settings.scheme.gamma;
    q.rho0 = p.number(kIC, "rho0", Range{});
    q.u0 = -p.number(kIC, "speed", Range{});
    q.p0 = 0.0;  // the exact solution is for cold gas; the run's p0 only keeps SPH's u > 0
    return ExactSolution(ref::NohSolution(q));
  }

  std::vector<MetricFeature> metric_features(const ExactSolution& exact, double t,
                                             const MetricsSpec&) const override {
    return {{"the shock", exact.jump_positions(t).back()}};
  }

  // The post-shock density outside the wall-heating region.
  nlohmann::json metrics(const SampledExact& s, const ExactSolution& exact, double t,
                         const MetricsSpec&) const override {
    nlohmann::json m = nlohmann::json::object();
    const std::size_t n = s.coordinate.size();
    const double r_shock = exact.jump_positions(t).back();
    const double h = std::accumulate(s.h.begin(), s.h.end(), 0.0) / double(n);
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (s.coordinate[i] > 3 * h && s.coordinate[i] < r_shock - 3 * h) {
        sum += s.sph_rho[i];
        ++count;
      }
    }
    const double exact_rho = exact.at(0.5 * r_shock, t).rho;
    m["post_shock_density"] = count ? sum / double(count) : 0.0;
    m["post_shock_density_exact"] = exact_rho;
    m["post_shock_density_error"] = count ? (sum / double(count) - exact_rho) / exact_rho : 1.0;
    m["post_shock_window"] = {3 * h, r_shock - 3 * h};
    m["post_shock_particles"] = count;
    m["shock_radius_exact"] = r_shock;
    return m;
  }
};

}  // namespace

std::shared_ptr<const Problem> noh_problem() {
  return std::make_shared<Noh>();
}

}  // namespace shockbench::verification
