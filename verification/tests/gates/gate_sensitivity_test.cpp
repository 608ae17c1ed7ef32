// The gates must see a wrong answer. Each test builds runs whose "particles" carry a solution
// wrong in a known way (the star state 5% too dense and too high in pressure; the shock 2% late;
// the Riemann solution of the wrong adiabatic index), judges them by exactly the norms and
// metrics a run computes, and checks that the Sod gates of every dimension fail, naming the
// quantity that is wrong. A gate that passes such a run is a defect.

#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/reference/riemann.hpp>
#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/norms/case_norms.hpp>
#include <shockbench/verification/problems/problem_registry.hpp>

namespace shockbench::verification {
namespace {

namespace ref = shockbench::reference;

constexpr double kTime = 0.2;

ref::RiemannProblem sod(double gamma = 1.4) {
  return {.gamma = gamma, .left = {1.0, 0.0, 1.0}, .right = {0.125, 0.0, 0.1}, .x0 = 0.0};
}

// The particle state at x of a wrong solution.
using WrongState = std::function<ref::FlowState(double x)>;

// A run of `resolution` particles per unit length on [-0.5, 0.5] whose particles carry `wrong`,
// judged against the exact Sod solution as case_run judges a run of dimension `dim`.
RunOutcome judged_run(const WrongState& wrong, int dim, double resolution) {
  const ExactSolution exact{ref::RiemannSolution(sod())};
  MetricsSpec metrics;
  metrics.bins = 200;
  metrics.window_lo = -0.4;
  metrics.window_hi = 0.4;
  SampledExact s;
  const auto n = static_cast<std::size_t>(resolution);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = -0.5 + (static_cast<double>(i) + 0.5) / resolution;
    const ref::FlowState e = exact.at(x, kTime), w = wrong(x);
    s.coordinate.push_back(x);
    s.rho.push_back(e.rho), s.u.push_back(e.u), s.p.push_back(e.p), s.e.push_back(e.e);
    s.sph_rho.push_back(w.rho), s.sph_u.push_back(w.u), s.sph_p.push_back(w.p);
    s.sph_e.push_back(w.e);
    s.volume.push_back(1.0 / resolution);
    s.h.push_back(1.2 / resolution);
  }
  ErrorRow base;
  base.case_name = "sod";
  base.variant = "standard";
  base.dim = dim;
  base.resolution = resolution;
  base.time = kTime;
  RunOutcome out;
  out.ok = true;
  out.errors = compute_error_rows(s, dim, exact.jump_positions(kTime), metrics, base);
  out.metrics = find_problem("sod")->metrics(s, exact, kTime, metrics);
  return out;
}

// The ids of the standard variant's Sod gates of `dim` on the solution (norms, orders,
// metrics) that fail when every run they ask for carries `wrong`.
std::set<std::string> failing_gates(const WrongState& wrong, int dim, int* judged) {
  std::set<std::string> failed;
  *judged = 0;
  for (const Gate& g : embedded_gates()) {
    if (g.case_name != "sod" || g.dim != dim || g.variant != "standard" || !g.overrides.empty()) {
      continue;
    }
    if (g.quantity != "norm" && g.quantity != "order" && g.quantity != "metric") continue;
    ++*judged;
    // A gate that cannot be judged (the order of an error that is zero at every rung) does not
    // pass either.
    try {
      const GateResult r = evaluate_gate(
          g, [&](const CaseRequest& q) { return judged_run(wrong, q.dim, q.resolution); });
      if (!r.pass) failed.insert(g.id);
    } catch (const std::exception&) {
      failed.insert(g.id);
    }
  }
  return failed;
}

const ref::RiemannSolution& exact_sod() {
  static const ref::RiemannSolution s(sod());
  return s;
}

// The exact solution with rho and p 5% too high on the star plateau left of the contact.
ref::FlowState star_five_percent_off(double x) {
  ref::FlowState s = exact_sod().state(x, kTime);
  const auto jumps = exact_sod().jumps(kTime);  // head, tail, contact, shock
  if (x > jumps[1].position && x < jumps[2].position) {
    s.rho *= 1.05;
    s.p *= 1.05;
  }
  return s;
}

// The exact solution with the shock 2% of its travel behind where it should be.
ref::FlowState shock_two_percent_late(double x) {
  const double shock = exact_sod().jumps(kTime).back().position;
  const double late = shock - 0.02 * (shock - sod().x0);
  if (x >= late && x < shock) return exact_sod().state(shock + 1e-9, kTime);
  return exact_sod().state(x, kTime);
}

// The exact solution of the same data with gamma = 5/3.
ref::FlowState wrong_gamma(double x) {
  static const ref::RiemannSolution s(sod(5.0 / 3.0));
  return s.state(x, kTime);
}

bool contains(const std::set<std::string>& ids, const std::string& part) {
  for (const auto& id : ids) {
    if (id.find(part) != std::string::npos) return true;
  }
  return false;
}

std::string joined(const std::set<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += id + " ";
  return out;
}

class GateSensitivity : public ::testing::TestWithParam<int> {};

TEST_P(GateSensitivity, TheExactSolutionPassesEveryMetricAndNormGate) {
  int judged = 0;
  const auto failed =
      failing_gates([](double x) { return exact_sod().state(x, kTime); }, GetParam(), &judged);
  ASSERT_GT(judged, 0);
  // Orders of an error that is zero at every rung are undefined; every other gate passes.
  for (const auto& id : failed) EXPECT_NE(id.find("order"), std::string::npos) << id;
}

TEST_P(GateSensitivity, AStarStateFivePercentOffFailsTheStarGates) {
  int judged = 0;
  const auto failed = failing_gates(star_five_percent_off, GetParam(), &judged);
  EXPECT_TRUE(contains(failed, "star-density")) << joined(failed);
  EXPECT_TRUE(contains(failed, "star-pressure")) << joined(failed);
}

TEST_P(GateSensitivity, AShockTwoPercentLateFailsTheShockGate) {
  int judged = 0;
  const auto failed = failing_gates(shock_two_percent_late, GetParam(), &judged);
  EXPECT_TRUE(contains(failed, "shock-position")) << joined(failed);
}

TEST_P(GateSensitivity, TheWrongAdiabaticIndexFailsTheStarGates) {
  int judged = 0;
  const auto failed = failing_gates(wrong_gamma, GetParam(), &judged);
  EXPECT_TRUE(contains(failed, "star-")) << joined(failed);
  EXPECT_TRUE(contains(failed, "shock-position")) << joined(failed);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, GateSensitivity, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace shockbench::verification
