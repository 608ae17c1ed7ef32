#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/verification/gates/gates.hpp>

namespace shockbench::verification {
namespace {

const char* kGates = R"(
- id: order-gate
  case: sod
  dim: 1
  ladder: [100, 200, 400]
  quantity: order
  field: rho
  norm: L1
  min: 0.8
  reason: "test"
- id: norm-gate
  case: sod
  dim: 1
  resolution: 200
  quantity: norm
  norm: Linf
  max: 0.5
  reason: "test"
- id: metric-gate
  case: sedov
  dim: 2
  resolution: 64
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "test"
)";

// A fake run: L1 = 0.3 h (first order), Linf = 0.6 at every resolution, radius error -0.03.
RunOutcome fake(const CaseRequest& r) {
  RunOutcome o;
  o.ok = true;
  ErrorRow row;
  row.field = "rho";
  row.weighting = "particle";
  row.profile = "particles";
  row.h_mean = 1.0 / r.resolution;
  row.L1 = 0.3 * row.h_mean;
  row.Linf = 0.6;
  o.errors = {row};
  o.metrics = {{"shock_radius_error", -0.03}};
  o.folder = "fake";
  return o;
}

TEST(Gates, ParseAndJudgeOrderNormAndMetricGates) {
  const auto gates = parse_gates(kGates, "test.yaml");
  ASSERT_EQ(gates.size(), 3u);
  const auto order = evaluate_gate(gates[0], fake);
  EXPECT_NEAR(order.value, 1.0, 1e-12);
  EXPECT_TRUE(order.pass) << order.message;
  const auto norm = evaluate_gate(gates[1], fake);
  EXPECT_FALSE(norm.pass);  // 0.6 > 0.5
  EXPECT_NE(norm.message.find("sod 1D variant standard resolution 200"), std::string::npos)
      << norm.message;
  EXPECT_NE(norm.message.find("= 0.6, bound <= 0.5: FAIL"), std::string::npos) << norm.message;
  const auto metric = evaluate_gate(gates[2], fake);
  EXPECT_NEAR(metric.value, 0.03, 1e-15);  // absolute value taken
  EXPECT_FALSE(metric.pass);
}

// "The angle error decreases with resolution": |metric| at one resolution over |metric| at
// another, with an error that falls as 1/resolution in a fake run (signs alternating, so only
// the absolute values give the ratio 0.5).
TEST(Gates, MetricRatioComparesTwoResolutionsOfTheSameCase) {
  const std::string text = R"(
- id: beta-error-falls
  case: wedge
  dim: 2
  resolution: 200
  ratio_resolution: 100
  quantity: metric_ratio
  metric: beta_error_deg
  absolute: true
  max: 1.0
  reason: "test"
)";
  const auto gates = parse_gates(text, "test.yaml");
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].ratio_dim, 2);  // defaults to the gate's dim
  std::vector<CaseRequest> asked;
  auto provider = [&](const CaseRequest& r) {
    asked.push_back(r);
    RunOutcome o;
    o.ok = true;
    o.metrics = {{"beta_error_deg", (r.resolution == 200 ? -1.0 : 1.0) * 10.0 / r.resolution}};
    return o;
  };
  const auto result = evaluate_gate(gates[0], provider);
  EXPECT_NEAR(result.value, 0.5, 1e-15) << result.message;
  EXPECT_TRUE(result.pass) << result.message;
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[1].resolution, 100);
  EXPECT_EQ(asked[1].dim, 2);
  // Growing error: fails.
  auto growing = [](const CaseRequest& r) {
    RunOutcome o;
    o.ok = true;
    o.metrics = {{"beta_error_deg", r.resolution / 1000.0}};
    return o;
  };
  EXPECT_FALSE(evaluate_gate(gates[0], growing).pass);
  // Without ratio_resolution the gate is refused at parse time.
  const std::string bad =
      text.substr(0, text.find("  ratio_resolution")) + text.substr(text.find("  quantity"));
  EXPECT_THROW(parse_gates(bad, "test.yaml"), ParameterError);
}

TEST(Gates, MalformedGatesNameTheGateAndTheProblem) {
  try {
    parse_gates("- id: g1\n  case: sod\n  dim: 1\n  quantity: norm\n  max: 1\n  reason: r\n",
                "gates.yaml");
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("gate g1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_gates("- id: g2\n  case: sod\n  dim: 1\n  resolution: 1\n  quantity: speed\n"
                           "  max: 1\n  reason: r\n",
                           "gates.yaml"),
               ParameterError);
  EXPECT_THROW(parse_gates("- id: g3\n  case: sod\n  dim: 1\n  resolution: 1\n  quantity: norm\n"
                           "  reason: r\n",
                           "gates.yaml"),
               ParameterError);
}

TEST(Gates, ALabelPutsAGateInTheSlowSetAndAnUnknownLabelIsRefused) {
  const std::string base =
      "- id: g4\n  case: sod\n  dim: 1\n  resolution: 1\n  quantity: norm\n"
      "  max: 1\n  reason: r\n";
  EXPECT_FALSE(parse_gates(base, "gates.yaml").front().slow);
  EXPECT_TRUE(parse_gates(base + "  label: slow\n", "gates.yaml").front().slow);
  EXPECT_FALSE(parse_gates(base + "  label: accuracy\n", "gates.yaml").front().slow);
  try {
    parse_gates(base + "  label: nightly\n", "gates.yaml");
    ADD_FAILURE() << "an unknown label was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("label 'nightly'"), std::string::npos) << e.what();
  }
}

TEST(Gates, RanksAreForSlowGatesOnlyAndWithinRange) {
  const std::string base =
      "- id: g5\n  case: sedov\n  dim: 3\n  resolution: 1\n  quantity: norm\n"
      "  max: 1\n  reason: r\n";
  EXPECT_EQ(parse_gates(base, "gates.yaml").front().ranks, 1);
  EXPECT_EQ(parse_gates(base + "  label: slow\n  ranks: 2\n", "gates.yaml").front().ranks, 2);
  for (const auto& [extra, words] : std::vector<std::pair<std::string, std::string>>{
           {"  ranks: 2\n", "needs label: slow"},
           {"  label: slow\n  ranks: 0\n", "ranks 0 is out of range (allowed: 1 to 4096)"},
           {"  label: slow\n  ranks: 5000\n", "ranks 5000 is out of range"}}) {
    try {
      parse_gates(base + extra, "gates.yaml");
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
}

TEST(Gates, AMisspeltKeyIsRefusedWithTheKeysAllowed) {
  const std::string base =
      "- id: g5\n  case: sod\n  dim: 1\n  resolution: 1\n  quantity: norm\n"
      "  max: 1\n  reason: r\n";
  try {
    parse_gates(base + "  mni: 0.5\n", "gates.yaml");
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gates.yaml: gate g5: key 'mni' is unknown"), std::string::npos) << what;
    EXPECT_NE(what.find("min"), std::string::npos) << what;
  }
  const Gate g = parse_gates(base + "  measured: 0.25\n  commit: abc1234\n", "gates.yaml").front();
  ASSERT_TRUE(g.measured.has_value());
  EXPECT_EQ(*g.measured, 0.25);
  EXPECT_EQ(g.commit, "abc1234");
}

// A reason says why; the evidence is the measured value and its commit. A measured value outside
// its own bound means the gate was set on a run it would fail, or the bound was edited since.
TEST(Gates, EveryEmbeddedGateHasAReasonABoundAndAMeasuredValueInsideIt) {
  const auto gates = embedded_gates();
  EXPECT_FALSE(gates.empty());
  for (const auto& g : gates) {
    EXPECT_FALSE(g.reason.empty()) << g.id;
    EXPECT_EQ(g.reason.find("measured"), std::string::npos) << g.id << ": " << g.reason;
    EXPECT_TRUE(g.bound == "max" || g.bound == "min") << g.id;
    ASSERT_TRUE(g.measured.has_value()) << g.id << " has no measured value";
    EXPECT_FALSE(g.commit.empty()) << g.id << " has no commit";
    if (g.bound == "max") {
      EXPECT_LE(*g.measured, g.threshold) << g.id;
    } else {
      EXPECT_GE(*g.measured, g.threshold) << g.id;
    }
  }
}

}  // namespace
}  // namespace shockbench::verification
