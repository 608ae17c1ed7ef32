// The dashboard's data: records in commit order, quartiles per point, normalised values rescaled
// to the newest record's control time, verdicts against the previous record from the same
// compare logic, regressions listed, target quantities and status.

#include <vector>

#include "support/perf_test_records.hpp"
#include <gtest/gtest.h>

#include <shockbench/perf/dashboard_summary.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_rel;
using shockbench::testing::record;
using shockbench::testing::SyntheticBenchmark;

std::vector<SyntheticBenchmark> run(double code, double machine) {
  std::vector<SyntheticBenchmark> b{
      {"control/triad",
       "control",
       {4 * machine, 4.1 * machine, 3.9 * machine, 4.05 * machine, 3.95 * machine}},
      {"k/3D", "kernels", {}, "time/pair", 1e-10},
      {"other/x", "reference", {}},
      {"k/2D", "kernels", {}, "time/pair", 1e-10}};
  for (double v : {100.0, 101.0, 102.0, 103.0, 104.0}) {
    b[1].cpu_ns.push_back(v * code * machine);
    b[2].cpu_ns.push_back(v * 10);
    b[3].cpu_ns.push_back(v);
  }
  return b;
}

PerfHistory history() {
  PerfHistory h;
  // Recorded out of commit order: the dashboard orders by commit time.
  h.records.push_back(record("2026-12-14T01:00:00Z", "second", 200, run(1.2, 1.0)));  // slower code
  h.records.push_back(record("2026-12-14T02:00:00Z", "first", 100, run(1.0, 1.0)));
  h.records.push_back(
      record("2026-12-14T03:00:00Z", "third", 300, run(1.2, 2.0)));  // slower machine
  return h;
}

TEST(PerfDashboardSummary, SeriesVerdictsAndTargets) {
  const std::vector<PerfTarget> targets = perf_targets_from_yaml(
      "targets:\n  - benchmark: k/3D\n    quantity: time/pair\n"
      "    scale: 1.0e9\n    unit: ns/pair\n    max: 15\n",
      "t.yaml");
  const auto s = dashboard_summary(history(), targets, {});
  ASSERT_EQ(s["records"].size(), 3u);
  EXPECT_EQ(s["records"][0]["commit"], "first");
  EXPECT_EQ(s["records"][1]["commit"], "second");
  EXPECT_EQ(s["records"][2]["commit"], "third");
  // Control medians 4, 4, 8: the reference is the newest, 8.
  EXPECT_TRUE(close_rel(s["control_reference_ns"].get<double>(), 8.0, 1e-12, "control ref"));

  const nlohmann::json *k = nullptr, *sibling = nullptr, *other = nullptr;
  for (const auto& b : s["benchmarks"]) {
    if (b["name"] == "k/3D") k = &b;
    if (b["name"] == "k/2D") sibling = &b;
    if (b["name"] == "other/x") other = &b;
  }
  // Same family and counter as the target benchmark: same unit (one plot), but no target line.
  ASSERT_NE(sibling, nullptr);
  EXPECT_EQ((*sibling)["unit"], "ns/pair");
  EXPECT_TRUE((*sibling)["target"].is_null());
  ASSERT_NE(other, nullptr);
  EXPECT_EQ((*other)["unit"], "ns");
  EXPECT_EQ((*other)["quantity"], "cpu_time");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ((*k)["family"], "k");
  EXPECT_EQ((*k)["unit"], "ns/pair");  // the target's quantity, not ns per iteration
  EXPECT_EQ((*k)["target"], 0);
  const auto& p = (*k)["points"];
  ASSERT_EQ(p.size(), 3u);
  // time/pair of the first record: 102 ns * 1e-10 * 1e9 = 10.2 ns/pair (median), q1 10.1, q3 10.3.
  EXPECT_TRUE(close_rel(p[0]["median"].get<double>(), 10.2, 1e-12, "median"));
  EXPECT_TRUE(close_rel(p[0]["q1"].get<double>(), 10.1, 1e-12, "q1"));
  EXPECT_TRUE(close_rel(p[0]["q3"].get<double>(), 10.3, 1e-12, "q3"));
  // Normalised to the newest machine speed: first record x 8/4.
  EXPECT_TRUE(close_rel(p[0]["normalised"]["median"].get<double>(), 20.4, 1e-12, "normalised"));
  EXPECT_TRUE(p[0]["vs_previous"].is_null());
  EXPECT_EQ(p[1]["vs_previous"]["verdict"], "slower");  // code 20% slower
  EXPECT_EQ(p[1]["vs_previous"]["normalised_verdict"], "slower");
  EXPECT_EQ(p[2]["vs_previous"]["verdict"], "slower");                // machine 2x slower...
  EXPECT_EQ(p[2]["vs_previous"]["normalised_verdict"], "unchanged");  // ...which the control sees

  // Regressions: k/3D raw and normalised at record 1, raw at record 2; never the control.
  std::size_t raw = 0, normalised = 0;
  for (const auto& r : s["regressions"]) {
    EXPECT_EQ(r["benchmark"], "k/3D");
    (r["normalised"].get<bool>() ? normalised : raw) += 1;
  }
  EXPECT_EQ(raw, 2u);
  EXPECT_EQ(normalised, 1u);

  // Target: newest k/3D median 102 * 1.2 * 2 * 1e-1 = 24.48 ns/pair > 15: missed.
  ASSERT_EQ(s["targets"].size(), 1u);
  EXPECT_EQ(s["targets"][0]["latest"]["record"], 2);
  EXPECT_TRUE(close_rel(s["targets"][0]["latest"]["value"].get<double>(), 24.48, 1e-12, "latest"));
  EXPECT_EQ(s["targets"][0]["latest"]["met"], false);
  EXPECT_EQ(s["targets"][0]["series"][0]["met"], true);  // 10.2 <= 15
}

TEST(PerfDashboardSummary, FamilyIsTheNameBeforeTheFirstSlash) {
  EXPECT_EQ(benchmark_family("kernel_value_gradient/cubic/3D"), "kernel_value_gradient");
  EXPECT_EQ(benchmark_family("BM_SedovState1e6"), "BM_SedovState1e6");
}

}  // namespace
}  // namespace shockbench::perf
