#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/problems/problem.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

// What a problem asked for a dimension it does not run in says: the case and the dimensions.
template <int Dim>
[[noreturn]] void refuse_dimension(const Problem& problem, const PreparedCase<Dim>& prepared) {
  std::string dims;
  for (int d : problem.dimensions()) dims += (dims.empty() ? "" : ", ") + std::to_string(d);
  throw ParameterError("--dim: case " + prepared.settings.case_name + " runs in " + dims
                       + " dimensions only");
}

}  // namespace

sv::InitialConditions<1> Problem::initial_state(PreparedCase<1>& prepared) const {
  refuse_dimension(*this, prepared);
}
sv::InitialConditions<2> Problem::initial_state(PreparedCase<2>& prepared) const {
  refuse_dimension(*this, prepared);
}
sv::InitialConditions<3> Problem::initial_state(PreparedCase<3>& prepared) const {
  refuse_dimension(*this, prepared);
}

sv::BoundarySpec<1> Problem::boundaries(PreparedCase<1>& prepared) const {
  return prepared.initial.boundary;
}
sv::BoundarySpec<2> Problem::boundaries(PreparedCase<2>& prepared) const {
  return prepared.initial.boundary;
}
sv::BoundarySpec<3> Problem::boundaries(PreparedCase<3>& prepared) const {
  return prepared.initial.boundary;
}

std::optional<ExactSolution> Problem::exact_solution(const PreparedCase<1>&) const {
  return {};
}
std::optional<ExactSolution> Problem::exact_solution(const PreparedCase<2>&) const {
  return {};
}
std::optional<ExactSolution> Problem::exact_solution(const PreparedCase<3>&) const {
  return {};
}

std::vector<MetricFeature> Problem::metric_features(const ExactSolution&, double,
                                                    const MetricsSpec&) const {
  return {};
}

nlohmann::json Problem::metrics(const SampledExact&, const ExactSolution&, double,
                                const MetricsSpec&) const {
  return nlohmann::json::object();
}

nlohmann::json Problem::particle_metrics(const PreparedCase<1>&, const sv::ParticleSet<1>&,
                                         std::size_t, const std::filesystem::path&) const {
  return nlohmann::json::object();
}
nlohmann::json Problem::particle_metrics(const PreparedCase<2>&, const sv::ParticleSet<2>&,
                                         std::size_t, const std::filesystem::path&) const {
  return nlohmann::json::object();
}
nlohmann::json Problem::particle_metrics(const PreparedCase<3>&, const sv::ParticleSet<3>&,
                                         std::size_t, const std::filesystem::path&) const {
  return nlohmann::json::object();
}

}  // namespace shockbench::verification
