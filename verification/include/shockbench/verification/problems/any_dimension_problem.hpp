#pragma once
// A problem that runs in 1, 2 and 3 dimensions, written as templates: Derived defines
//   template <int Dim> solver::InitialConditions<Dim> initial_in(PreparedCase<Dim>&) const;
//   template <int Dim> std::optional<ExactSolution> exact_in(const PreparedCase<Dim>&) const;
// and this class turns them into the three overloads of each of Problem's functions.

#include <optional>
#include <vector>

#include <shockbench/verification/problems/case_setup.hpp>
#include <shockbench/verification/problems/problem.hpp>

namespace shockbench::verification {

template <class Derived>
class AnyDimensionProblem : public Problem {
 public:
  std::vector<int> dimensions() const override { return {1, 2, 3}; }

  solver::InitialConditions<1> initial_state(PreparedCase<1>& c) const override {
    return self().template initial_in<1>(c);
  }
  solver::InitialConditions<2> initial_state(PreparedCase<2>& c) const override {
    return self().template initial_in<2>(c);
  }
  solver::InitialConditions<3> initial_state(PreparedCase<3>& c) const override {
    return self().template initial_in<3>(c);
  }

  std::optional<ExactSolution> exact_solution(const PreparedCase<1>& c) const override {
    return self().template exact_in<1>(c);
  }
  std::optional<ExactSolution> exact_solution(const PreparedCase<2>& c) const override {
    return self().template exact_in<2>(c);
  }
  std::optional<ExactSolution> exact_solution(const PreparedCase<3>& c) const override {
    return self().template exact_in<3>(c);
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace shockbench::verification
