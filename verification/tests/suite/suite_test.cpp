// The verification suite's planning, judging, fitting and comparison, on fake runs whose errors
// are known exactly (L1 = C h^p), and its runner on a program that dies without writing results.

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/testing/files.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/suite/suite_results.hpp>
#include <shockbench/verification/suite/suite_runner.hpp>
#include <shockbench/verification/suite/variant_comparison.hpp>

namespace shockbench::verification {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

std::vector<Gate> two_gates() {
  return parse_gates(R"(
- id: sod-order
  case: sod
  dim: 1
  ladder: [100, 200, 400]
  quantity: order
  field: rho
  norm: L1
  min: 0.8
  reason: "first order"
- id: sod-norm-800
  case: sod
  dim: 1
  resolution: 800
  quantity: norm
  field: rho
  norm: L1
  max: 1.0e-4
  reason: "too tight on purpose"
- id: sedov-slow
  case: sedov
  dim: 2
  resolution: 256
  quantity: metric
  metric: shock_radius_error
  max: 0.02
  label: slow
  reason: "slow"
)",
                     "test.yaml");
}

// L1 = c h^p with h = 1/resolution, for rho in both weightings.
RunOutcome fake_run(const PlannedRun& r, double c, double p) {
  RunOutcome o;
  o.ok = true;
  o.folder = r.folder;
  o.run = {{"wall_s", 0.01 * r.request.resolution},
           {"particles", std::size_t(r.request.resolution)},
           {"mean_neighbours", 4.0}};
  for (const char* w : {"particle", "volume"}) {
    ErrorRow row;
    row.case_name = r.request.case_name;
    row.variant = r.request.variant;
    row.dim = r.request.dim;
    row.resolution = r.request.resolution;
    row.field = "rho";
    row.weighting = w;
    row.profile = "particles";
    row.mask = "x in [-0.4, 0.4]";
    row.h_mean = 1.0 / r.request.resolution;
    row.L1 = c * std::pow(row.h_mean, p);
    o.errors.push_back(row);
  }
  return o;
}

TEST(SuitePlan, QuickSodIsItsQuickLadderPlusTheGatesRunsSortedAndUnique) {
  SuiteSelection s;
  s.cases = {"sod:1"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, two_gates());
  // quick_1d is [100, 200, 400, 800] in verification/cases/sod.yaml; the gates add nothing new.
  ASSERT_EQ(plan.runs.size(), 4u);
  const double expected[] = {100, 200, 400, 800};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(plan.runs[i].request.resolution, expected[i]);
    EXPECT_EQ(plan.runs[i].request.dim, 1);
    EXPECT_TRUE(plan.runs[i].on_ladder);
  }
  EXPECT_EQ(plan.runs[0].folder, "sod-1d-standard-n100");
  // The slow Sedov gate is neither in the quick suite nor in a Sod-only one.
  ASSERT_EQ(plan.gates.size(), 2u);
  s.cases = {"sedov:2"};
  EXPECT_EQ(plan_suite(CaseLibrary::embedded(), s, two_gates()).gates.size(), 0u)
      << "the quick suite leaves out slow gates";
  s.kind = SuiteKind::full;
  const SuitePlan full = plan_suite(CaseLibrary::embedded(), s, two_gates());
  ASSERT_EQ(full.gates.size(), 1u) << "the full suite has them";
  EXPECT_TRUE(std::any_of(full.runs.begin(), full.runs.end(), [](const PlannedRun& r) {
    return r.folder == "sedov-2d-standard-n256";
  }));
  s.variants = {"monaghan92"};
  EXPECT_EQ(plan_suite(CaseLibrary::embedded(), s, two_gates()).gates.size(), 0u)
      << "a gate of variant standard is not in a suite without it";
}

TEST(SuitePlan, RefusesUnknownCasesDimensionsAndVariantsNamingTheAllowedOnes) {
  SuiteSelection s;
  s.cases = {"sodd"};
  EXPECT_THROW(plan_suite(CaseLibrary::embedded(), s, {}), ParameterError);
  s.cases = {"sedov:1"};
  try {
    plan_suite(CaseLibrary::embedded(), s, {});
    ADD_FAILURE() << "sedov:1 accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("runs in 2, 3 dimensions"), std::string::npos) << e.what();
  }
  s.cases = {};
  s.variants = {"standard", "nope"};
  try {
    plan_suite(CaseLibrary::embedded(), s, {});
    ADD_FAILURE() << "variant nope accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("variant 'nope' is unknown (allowed: standard"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_suite_kind("medium"), ParameterError);
}

TEST(SuitePlan, OverridesGiveTheirOwnFolder) {
  const CaseRequest plain{"sod", 1, 100, "standard", {}};
  const CaseRequest set{"sod", 1, 100, "standard", {"Scheme:cfl=0.2"}};
  const CaseRequest other{"sod", 1, 100, "standard", {"Scheme:cfl=0.25"}};
  EXPECT_EQ(suite_folder_name(plain), "sod-1d-standard-n100");
  EXPECT_NE(suite_folder_name(set), suite_folder_name(plain));
  EXPECT_NE(suite_folder_name(set), suite_folder_name(other));
}

TEST(SuiteResults, GatesAndFitsAreJudgedOnTheSuitesOwnRuns) {
  SuiteSelection s;
  s.cases = {"sod:1"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, two_gates());
  std::vector<RunOutcome> outcomes;
  for (const auto& r : plan.runs) outcomes.push_back(fake_run(r, 0.3, 0.9));
  const auto gates = judge_gates(plan, outcomes);
  ASSERT_EQ(gates.size(), 2u);
  EXPECT_TRUE(gates[0].result.pass);
  EXPECT_TRUE(close_rel(gates[0].result.value, 0.9, 1e-12, "order over 100-400"));
  EXPECT_EQ(gates[0].mask, "x in [-0.4, 0.4]");
  // L1 at 800 = 0.3 / 800^0.9 = 7.3e-4 > 1e-4: fails.
  EXPECT_FALSE(gates[1].result.pass);
  EXPECT_TRUE(close_rel(gates[1].result.value, 0.3 * std::pow(1.0 / 800, 0.9), 1e-12, "L1 800"));

  const auto fits = fit_suite(plan, outcomes);
  ASSERT_EQ(fits.size(), 2u);  // rho in two weightings
  EXPECT_EQ(fits[0].h.size(), 4u);
  EXPECT_TRUE(close_rel(fits[0].fit.order, 0.9, 1e-12, "fitted order"));
  EXPECT_TRUE(close_abs(fits[0].fit.r_squared, 1.0, 1e-12, "R^2 of an exact power law"));

  const std::string table = gate_table(gates, plan, outcomes);
  EXPECT_LT(table.find("FAIL"), table.find("PASS")) << "failures first:\n" << table;
  EXPECT_NE(table.find("1 of 2 gates passed; 4 of 4 runs finished"), std::string::npos) << table;

  const auto j = results_json({"quick", "2026-12-14T00:00:00Z", 1.0, {"standard"}}, plan, outcomes,
                              gates, fits);
  EXPECT_EQ(j["gates"].size(), 2u);
  EXPECT_EQ(j["gates"][1]["pass"], false);
  EXPECT_TRUE(j["gates"][0]["resolution"].is_null()) << "a ladder gate has no single resolution";
  EXPECT_EQ(j["runs"][0]["folder"], "runs/sod-1d-standard-n100");
  EXPECT_EQ(j["totals"]["gates_passed"], 1);
}

TEST(SuiteResults, AGateWhoseRunFailedFailsWithTheRunsError) {
  SuiteSelection s;
  s.cases = {"sod:1"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, two_gates());
  std::vector<RunOutcome> outcomes;
  for (const auto& r : plan.runs) outcomes.push_back(fake_run(r, 0.3, 1.0));
  outcomes[1].ok = false;  // n200
  outcomes[1].error = "NaN in density of particle 7 at step 3";
  const auto gates = judge_gates(plan, outcomes);
  EXPECT_FALSE(gates[0].result.pass);
  EXPECT_NE(gates[0].error.find("NaN in density"), std::string::npos) << gates[0].error;
  const std::string table = gate_table(gates, plan, outcomes);
  EXPECT_NE(table.find("not judged"), std::string::npos) << table;
  EXPECT_NE(table.find("sod-1d-standard-n200: NaN in density"), std::string::npos) << table;
  // The fit leaves the failed run out: three points remain.
  const auto fits = fit_suite(plan, outcomes);
  ASSERT_FALSE(fits.empty());
  EXPECT_EQ(fits[0].h.size(), 3u);
}

TEST(VariantComparison, TheSmallestErrorAtTheCommonFinestResolutionIsBest) {
  SuiteSelection s;
  s.cases = {"sod:1"};
  s.variants = {"standard", "monaghan92"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, {});
  std::vector<RunOutcome> outcomes;
  for (const auto& r : plan.runs) {
    outcomes.push_back(fake_run(r, r.request.variant == "standard" ? 0.3 : 0.2, 0.8));
  }
  const auto fits = fit_suite(plan, outcomes);
  const auto cases = compare_variants(plan, outcomes, fits);
  ASSERT_EQ(cases.size(), 1u);
  ASSERT_EQ(cases[0].rows.size(), 2u);
  EXPECT_EQ(cases[0].best[0], "monaghan92");  // rho
  EXPECT_TRUE(close_rel(cases[0].rows[0].order[0], 0.8, 1e-12, "order in the comparison"));
  EXPECT_EQ(cases[0].rows[0].resolution, 800);
  EXPECT_TRUE(close_rel(cases[0].rows[0].ladder_wall_s, 0.01 * (100 + 200 + 400 + 800), 1e-12,
                        "wall time of the ladder"));
  const std::string table = comparison_table(cases);
  EXPECT_NE(table.find("*"), std::string::npos) << table;
}

// The flow cases have no L1 against an exact solution: the comparison shows their metrics (the
// finest run's), and only the metrics some run has.
TEST(VariantComparison, ShowsTheFinestRunsCaseMetrics) {
  SuiteSelection s;
  s.cases = {"wedge:2"};
  s.variants = {"standard", "rsph"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, {});
  std::vector<RunOutcome> outcomes;
  for (const auto& r : plan.runs) {
    RunOutcome o;
    o.ok = true;
    o.run = {{"wall_s", 1.0}, {"particles", 100}};
    const double sign = r.request.variant == "rsph" ? -1.0 : 1.0;
    o.metrics = {{"beta_error_deg", sign * 10.0 / r.request.resolution}, {"detached", false}};
    outcomes.push_back(o);
  }
  const auto cases = compare_variants(plan, outcomes, fit_suite(plan, outcomes));
  ASSERT_EQ(cases.size(), 1u);
  for (const auto& row : cases[0].rows) {
    ASSERT_EQ(row.metrics.count("beta_error_deg"), 1u) << row.variant;
    const double expected = (row.variant == "rsph" ? -10.0 : 10.0) / row.resolution;
    EXPECT_EQ(row.metrics.at("beta_error_deg"), expected) << row.variant;
    EXPECT_EQ(row.metrics.count("detached"), 0u);  // not a listed number
  }
  const std::string table = comparison_table(cases);
  EXPECT_NE(table.find("beta_error_deg"), std::string::npos) << table;
  EXPECT_EQ(table.find("corner_pressure_error"), std::string::npos) << table;
  EXPECT_EQ(comparison_json(cases)[0]["variants"][0]["metrics"].size(), 1u);
}

TEST(SuiteRunner, ARunWhoseProcessDiesFailsAloneAndTheSuiteGoesOn) {
  namespace fs = std::filesystem;
  const fs::path out =
      fs::temp_directory_path() / ("shockbench_suite_" + std::to_string(::getpid()));
  fs::remove_all(out);
  SuiteSelection s;
  s.cases = {"sod:1"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, {});
  SuiteRunOptions o;
  o.out = out;
  o.program = "/bin/false";  // exits 1 at once, writing nothing
  o.jobs = 2;
  std::size_t events = 0;
  const auto outcomes = run_suite(CaseLibrary::embedded(), plan, o,
                                  [&](const RunEvent& e) { events += e.total > 0 ? 1 : 0; });
  ASSERT_EQ(outcomes.size(), plan.runs.size());
  EXPECT_EQ(events, plan.runs.size());
  for (const auto& oc : outcomes) {
    EXPECT_FALSE(oc.ok);
    EXPECT_NE(oc.error.find("ended with status 1 without writing its results"), std::string::npos)
        << oc.error;
  }
  EXPECT_TRUE(fs::exists(out / "runs" / "sod-1d-standard-n100" / "run.json"));
  EXPECT_FALSE(fs::exists(out / "runs" / ".partial"));
  fs::remove_all(out);
}

// A run process killed by a signal has died even if it got as far as its run.json; what a
// killed suite left in runs/.partial is gone once the next suite in that folder ends.
TEST(SuiteRunner, ARunKilledAfterWritingItsResultsFailsAndLeftoversAreCleared) {
  namespace fs = std::filesystem;
  const shockbench::testing::TemporaryFolder dir("shockbench_suite_killed");
  const fs::path program = dir.path / "writes_then_dies";
  shockbench::testing::write_text(
      program,
      "#!/bin/sh\n"
      "while [ $# -gt 0 ]; do case $1 in --dim) d=$2;; --resolution) n=$2;; --variant) v=$2;;\n"
      "  --out) o=$2;; esac; shift; done\n"
      "f=$o/sod-${d}d-$v-n$n; mkdir -p $f\n"
      "echo '{\"status\": \"ok\"}' > $f/run.json; echo '[]' > $f/errors.json\n"
      "echo '{}' > $f/metrics.json; kill -9 $$\n");
  fs::permissions(program, fs::perms::owner_all);
  const fs::path leftover =
      dir.path / "out" / "runs" / ".partial" / "sod-1d-old" / "run.json.tmp.1";
  shockbench::testing::write_text(leftover, "{");
  SuiteSelection s;
  s.cases = {"sod:1"};
  const SuitePlan plan = plan_suite(CaseLibrary::embedded(), s, {});
  SuiteRunOptions o;
  o.out = dir.path / "out";
  o.program = program;
  o.jobs = 1;
  const auto outcomes = run_suite(CaseLibrary::embedded(), plan, o, {});
  ASSERT_EQ(outcomes.size(), plan.runs.size());
  for (const auto& oc : outcomes) {
    EXPECT_FALSE(oc.ok);
    EXPECT_EQ(oc.error, "the run process was killed by signal 9");
  }
  EXPECT_FALSE(fs::exists(o.out / "runs" / ".partial"));
}

}  // namespace
}  // namespace shockbench::verification
