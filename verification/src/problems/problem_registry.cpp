// The table of problems. A new problem is one file defining its factory, and one line here.

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include <shockbench/verification/problems/problem_registry.hpp>

namespace shockbench::verification {

// Defined in the problems' own files.
std::shared_ptr<const Problem> sod_problem();
std::shared_ptr<const Problem> sedov_problem();
std::shared_ptr<const Problem> noh_problem();
std::shared_ptr<const Problem> wedge_problem();
std::shared_ptr<const Problem> windtunnel_step_problem();

namespace {

struct Registry {
  std::mutex mutex;
  std::vector<std::shared_ptr<const Problem>> problems = {
      sod_problem(), sedov_problem(), noh_problem(), wedge_problem(), windtunnel_step_problem()};
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::vector<std::string> problem_names() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& p : r.problems) names.push_back(p->name());
  return names;
}

std::shared_ptr<const Problem> find_problem(const std::string& name) {
  Registry& r = registry();
  {
    const std::lock_guard lock(r.mutex);
    for (const auto& p : r.problems) {
      if (p->name() == name) return p;
    }
  }
  std::string known;
  for (const auto& n : problem_names()) known += (known.empty() ? "" : ", ") + n;
  throw ParameterError("problem '" + name + "' is unknown (allowed: " + known + ")");
}

void register_problem(std::shared_ptr<const Problem> problem) {
  if (!problem) throw std::invalid_argument("register_problem: no problem");
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  const std::string name = problem->name();
  if (std::any_of(r.problems.begin(), r.problems.end(),
                  [&](const auto& p) { return p->name() == name; })) {
    throw std::invalid_argument("register_problem: a problem named '" + name + "' exists");
  }
  r.problems.push_back(std::move(problem));
}

}  // namespace shockbench::verification
