#include <shockbench/verification/norms/exact_solution.hpp>

namespace shockbench::verification {

std::vector<reference::Jump> ExactSolution::jumps(double t) const {
  if (t <= 0) return {};
  return solution_->jumps(t);
}

std::vector<double> ExactSolution::jump_positions(double t) const {
  std::vector<double> out;
  for (const auto& j : jumps(t)) out.push_back(j.position);
  return out;
}

}  // namespace shockbench::verification
