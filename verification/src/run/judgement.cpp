#include <algorithm>
#include <cstdio>
#include <string>

#include <shockbench/reference/flow_state.hpp>
#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot_reference.hpp>
#include <shockbench/verification/run/judgement.hpp>

namespace shockbench::verification {

namespace sv = shockbench::solver;

template <int Dim>
Judgement judge_particles(const Problem& problem, const ExactSolution& exact,
                          const sv::ParticleSet<Dim>& particles, std::size_t n, double t,
                          const MetricsSpec& metrics, const ErrorRow& base) {
  Judgement j;
  j.sampled = sample_exact(particles, n, exact, t, metrics.profile);
  ErrorRow row = base;
  row.dim = Dim;
  row.time = t;
  j.errors = compute_error_rows(j.sampled, Dim, exact.jump_positions(t), metrics, row);
  j.metrics = problem.metrics(j.sampled, exact, t, metrics);
  return j;
}

void write_reference(const SampledExact& sampled, const ExactSolution& exact, double t,
                     const std::filesystem::path& snapshot) {
  std::vector<sv::ReferenceColumn> columns = {{"coordinate", sampled.coordinate},
                                              {"rho", sampled.rho},
                                              {"u", sampled.u},
                                              {"p", sampled.p},
                                              {"e", sampled.e}};
  sv::JumpTable table;
  table.state_names = {"rho", "u", "p", "e"};
  for (const auto& j : exact.jumps(t)) {
    table.jumps.push_back({j.position,
                           std::string(reference::to_string(j.kind)),
                           {j.left.rho, j.left.u, j.left.p, j.left.e},
                           {j.right.rho, j.right.u, j.right.p, j.right.e}});
  }
  sv::write_reference(snapshot, columns, table);
}

void write_exact_profile(const SampledExact& sampled, const ExactSolution& exact, double t,
                         bool radial, const std::filesystem::path& file) {
  const auto [lo_it, hi_it] =
      std::minmax_element(sampled.coordinate.begin(), sampled.coordinate.end());
  const double lo = radial ? 0.0 : *lo_it, hi = *hi_it;
  std::string csv = radial ? "r,rho,u,p,e\n" : "x,rho,u,p,e\n";
  for (int i = 0; i < 2000; ++i) {
    const double c = lo + (i + 0.5) * (hi - lo) / 2000.0;
    const auto st = exact.at(c, t);
    char line[160];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", c, st.rho, st.u, st.p,
                  st.e);
    csv += line;
  }
  sv::write_file_atomically(file, csv);
}

template Judgement judge_particles<1>(const Problem&, const ExactSolution&,
                                      const sv::ParticleSet<1>&, std::size_t, double,
                                      const MetricsSpec&, const ErrorRow&);
template Judgement judge_particles<2>(const Problem&, const ExactSolution&,
                                      const sv::ParticleSet<2>&, std::size_t, double,
                                      const MetricsSpec&, const ErrorRow&);
template Judgement judge_particles<3>(const Problem&, const ExactSolution&,
                                      const sv::ParticleSet<3>&, std::size_t, double,
                                      const MetricsSpec&, const ErrorRow&);

}  // namespace shockbench::verification
