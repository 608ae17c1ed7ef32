#pragma once
// The table of problems: the ones compiled into the library (problem_registry.cpp, in the order
// Case:problem lists them), and any added at run time (the tests' worked example).

#include <memory>
#include <string>
#include <vector>

#include <shockbench/verification/problems/problem.hpp>

namespace shockbench::verification {

// The names of every problem, in table order: the choice list of Case:problem.
std::vector<std::string> problem_names();

// The problem named `name`; throws ParameterError naming it and the known ones.
std::shared_ptr<const Problem> find_problem(const std::string& name);

// Adds a problem for the rest of the program; throws std::invalid_argument if the name is taken.
// Safe to call while other threads look problems up.
void register_problem(std::shared_ptr<const Problem> problem);

}  // namespace shockbench::verification
