#pragma once
// The worked example of docs/extending.md: a problem compiled into the tests only. A uniform gas
// streams along x through a periodic box; the exact solution is the initial state itself, so
// every error norm measures what the scheme does to a state it must leave alone. A problem of the
// library is the same class in src/problems/<name>.cpp with a factory in problem_registry.cpp.
//
// Keys: InitialConditions: gamma, rho, p, speed (along x), length (1): the box [0, length]^d.

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <shockbench/solver/setups/lattice_density.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/problems/any_dimension_problem.hpp>
#include <shockbench/verification/problems/problem_registry.hpp>

namespace shockbench::verification::example {

// The same state everywhere at every time, with no jump.
struct UniformState {
  reference::FlowState value;
  reference::FlowState state(double, double) const { return value; }
  std::vector<reference::Jump> jumps(double) const { return {}; }
};

class UniformFlow final : public AnyDimensionProblem<UniformFlow> {
 public:
  std::string name() const override { return "uniform_flow"; }

  double particle_estimate(ParameterSet p, const CaseSettings& s) const override {
    return std::pow(p.number("InitialConditions", "length", Range{}, 1.0) * s.resolution + 1.0,
                    s.dim);
  }

  template <int Dim>
  solver::InitialConditions<Dim> initial_in(PreparedCase<Dim>& c) const {
    namespace sv = shockbench::solver;
    const sv::Scheme& scheme = c.settings.scheme;
    const reference::FlowState q = read_state(c.parameters, scheme.gamma);
    const double length =
        c.parameters.number("InitialConditions", "length", Range::positive(), 1.0);
    const auto lattice =
        sv::make_lattice<Dim>(sv::LatticeType::cubic, sv::Vec<Dim>::Zero(),
                              sv::Vec<Dim>::Constant(length), 1.0 / c.settings.resolution);
    // Masses such that SPH's summation density of the lattice is rho (lattice_density.hpp).
    const double mass =
        q.rho * lattice.geometry.cell_volume
        / sv::lattice_summation_factor<Dim>(scheme.kernel, sv::LatticeType::cubic, scheme.eta,
                                            scheme.smoothing == sv::SmoothingMode::adaptive);
    sv::InitialConditions<Dim> out;
    out.particles.resize(lattice.positions.size());
    for (std::size_t i = 0; i < lattice.positions.size(); ++i) {
      out.particles.x[i] = lattice.positions[i];
      out.particles.v[i] = sv::Vec<Dim>::Zero();
      out.particles.v[i][0] = q.u;
      out.particles.m[i] = mass;
      out.particles.rho[i] = q.rho;
      out.particles.u[i] = q.e;
      out.particles.p[i] = q.p;
      out.particles.cs[i] = std::sqrt(scheme.gamma * q.p / q.rho);
      out.particles.h[i] = scheme.eta / c.settings.resolution;
      out.particles.omega[i] = 1.0;
      out.particles.alpha[i] = scheme.alpha;
      out.particles.id[i] = static_cast<std::int64_t>(i);
    }
    out.gamma = scheme.gamma;
    out.lattices = {lattice.geometry};
    std::array<sv::FaceKind, Dim> faces;
    faces.fill(sv::FaceKind::periodic);
    out.boundary = sv::BoxFaces<Dim>::with_axes(lattice.geometry.lo, lattice.geometry.hi, faces);
    return out;
  }

  template <int Dim>
  std::optional<ExactSolution> exact_in(const PreparedCase<Dim>& c) const {
    ParameterSet p = c.parameters;  // a copy: reading marks keys, nothing else changes
    return ExactSolution(UniformState{read_state(p, c.settings.scheme.gamma)});
  }

  // The spread of the final densities relative to the state's: zero for a scheme that leaves a
  // uniform state alone.
  nlohmann::json metrics(const SampledExact& s, const ExactSolution& exact, double t,
                         const MetricsSpec&) const override {
    const auto [lo, hi] = std::minmax_element(s.sph_rho.begin(), s.sph_rho.end());
    return {{"density_spread", (*hi - *lo) / exact.at(0.0, t).rho}};
  }

 private:
  static reference::FlowState read_state(ParameterSet& p, double gamma) {
    reference::FlowState q;
    q.rho = p.number("InitialConditions", "rho", Range::positive());
    q.p = p.number("InitialConditions", "p", Range::positive());
    q.u = p.number("InitialConditions", "speed", Range{});
    q.e = q.p / ((gamma - 1.0) * q.rho);
    return q;
  }
};

// Adds the example to the table once per test program.
inline void register_uniform_flow() {
  static const bool registered = (register_problem(std::make_shared<UniformFlow>()), true);
  (void)registered;
}

}  // namespace shockbench::verification::example
