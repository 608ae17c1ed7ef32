#include <shockbench/verification/problems/exact_solution.hpp>

namespace shockbench::verification {

std::string ExactSolution::name() const {
  switch (solution_.index()) {
    case 0:
      return "riemann";
    case 1:
      return "sedov";
    default:
      return "noh";
  }
}

reference::FlowState ExactSolution::at(double c, double t) const {
  return std::visit([&](const auto& s) { return s.state(c, t); }, solution_);
}

std::vector<reference::Jump> ExactSolution::jumps(double t) const {
  if (t <= 0) return {};
  return std::visit([&](const auto& s) { return s.jumps(t); }, solution_);
}

std::vector<double> ExactSolution::jump_positions(double t) const {
  std::vector<double> out;
  for (const auto& j : jumps(t)) out.push_back(j.position);
  return out;
}

}  // namespace shockbench::verification
