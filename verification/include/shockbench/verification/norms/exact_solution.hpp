#pragma once
// The exact solution a case is judged against, behind one interface: a profile in the case's
// profile coordinate (x, or r = |x|), sampled at particle coordinates, with the positions of its
// jumps. Any solution type with the reference/ solutions' two functions will do:
//   reference::FlowState state(double c, double t) const;
//   std::vector<reference::Jump> jumps(double t) const;

#include <memory>
#include <utility>
#include <vector>

#include <shockbench/reference/flow_state.hpp>

namespace shockbench::verification {

enum class ProfileCoordinate { x, r };

class ExactSolution {
 public:
  template <class Solution>
  explicit ExactSolution(Solution s) : solution_(std::make_shared<Held<Solution>>(std::move(s))) {}

  // The state at profile coordinate c (x, or r >= 0) and time t.
  reference::FlowState at(double c, double t) const { return solution_->state(c, t); }
  // Positions (in the profile coordinate) of the jumps at time t, sorted.
  std::vector<double> jump_positions(double t) const;
  std::vector<reference::Jump> jumps(double t) const;

 private:
  struct Solution {
    virtual ~Solution() = default;
    virtual reference::FlowState state(double c, double t) const = 0;
    virtual std::vector<reference::Jump> jumps(double t) const = 0;
  };
  template <class S>
  struct Held final : Solution {
    explicit Held(S s) : solution(std::move(s)) {}
    reference::FlowState state(double c, double t) const override { return solution.state(c, t); }
    std::vector<reference::Jump> jumps(double t) const override { return solution.jumps(t); }
    S solution;
  };
  std::shared_ptr<const Solution> solution_;  // immutable, so copies may share it
};

}  // namespace shockbench::verification
