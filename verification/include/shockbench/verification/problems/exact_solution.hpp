#pragma once
// The exact solution a case is judged against, behind one interface: a profile in x (Sod,
// planar) or in r (Sedov, Noh), sampled at particle coordinates, with the positions of its jumps.

#include <string>
#include <variant>
#include <vector>

#include <shockbench/reference/flow_state.hpp>
#include <shockbench/reference/noh.hpp>
#include <shockbench/reference/riemann.hpp>
#include <shockbench/reference/sedov.hpp>

namespace shockbench::verification {

enum class ProfileCoordinate { x, r };

class ExactSolution {
 public:
  explicit ExactSolution(reference::RiemannSolution s) : solution_(std::move(s)) {}
  explicit ExactSolution(reference::SedovSolution s) : solution_(std::move(s)) {}
  explicit ExactSolution(reference::NohSolution s) : solution_(std::move(s)) {}

  ProfileCoordinate coordinate() const {
    return std::holds_alternative<reference::RiemannSolution>(solution_) ? ProfileCoordinate::x
                                                                         : ProfileCoordinate::r;
  }
  // "riemann", "sedov", "noh"
  std::string name() const;
  // The state at profile coordinate c (x, or r >= 0) and time t.
  reference::FlowState at(double c, double t) const;
  // Positions (in the profile coordinate) of the jumps at time t, sorted.
  std::vector<double> jump_positions(double t) const;
  std::vector<reference::Jump> jumps(double t) const;

 private:
  std::variant<reference::RiemannSolution, reference::SedovSolution, reference::NohSolution>
      solution_;
};

}  // namespace shockbench::verification
