// Targets file: parsing with errors that name the entry and key, evaluation of a bound and of a
// speedup on synthetic records, and the repository's own perf/targets.yaml.

#include <stdexcept>
#include <string>

#include "support/perf_test_records.hpp"
#include <gtest/gtest.h>

#include <shockbench/perf/targets.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_rel;
using shockbench::testing::record;

const char* kTargets = R"(
targets:
  - label: kernel
    benchmark: k/3D
    quantity: time/pair
    scale: 1.0e9
    unit: ns/pair
    max: 1.5
  - benchmark: cells
    baseline: tree
    min_speedup: 8
)";

TEST(PerfTargets, ParsesBoundsAndSpeedups) {
  const auto t = perf_targets_from_yaml(kTargets, "targets.yaml");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].label, "kernel");
  EXPECT_EQ(t[0].quantity, "time/pair");
  EXPECT_EQ(t[0].unit, "ns/pair");
  EXPECT_EQ(*t[0].max, 1.5);
  EXPECT_EQ(t[0].scale, 1e9);
  EXPECT_EQ(t[1].label, "cells");  // the benchmark name when no label
  EXPECT_EQ(t[1].quantity, "cpu_time");
  EXPECT_EQ(*t[1].min_speedup, 8.0);
  EXPECT_EQ(t[1].baseline, "tree");
}

void expect_error(const std::string& yaml, const std::string& part) {
  try {
    perf_targets_from_yaml(yaml, "t.yaml");
    FAIL() << "accepted: " << yaml;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(PerfTargets, BadEntriesNameTheFileEntryAndKey) {
  expect_error("targets:\n  - benchmark: a\n    maximum: 3\n",
               "t.yaml: targets[0]: unknown key 'maximum'");
  expect_error("targets:\n  - benchmark: a\n", "exactly one of 'max' and 'min_speedup'");
  expect_error("targets:\n  - benchmark: a\n    max: 1\n    min_speedup: 2\n    baseline: b\n",
               "exactly one of");
  expect_error("targets:\n  - benchmark: a\n    min_speedup: 2\n", "needs 'baseline'");
  expect_error("targets:\n  - max: 1\n", "'benchmark' is required");
  expect_error("targets:\n  - benchmark: a\n    max: -1\n", "'max' must be a number > 0");
  expect_error("nothing: here\n", "expected a mapping with a 'targets' list");
  expect_error("targets: [", "not valid YAML");
}

TEST(PerfTargets, BoundIsCheckedOnTheMedianOfTheScaledCounter) {
  const auto targets = perf_targets_from_yaml(kTargets, "targets.yaml");
  // time/pair = cpu_ns * 1e-13 s: medians 1.2e-9 s -> 1.2 ns/pair (met), then 1.8 (missed).
  const auto fast =
      record("1", "c", 0, {{"k/3D", "kernels", {1.1e4, 1.2e4, 1.3e4}, "time/pair", 1e-13}});
  const auto slow =
      record("2", "c", 0, {{"k/3D", "kernels", {1.7e4, 1.8e4, 1.9e4}, "time/pair", 1e-13}});
  const auto a = evaluate_target(targets[0], fast);
  EXPECT_TRUE(a.has_data);
  EXPECT_TRUE(close_rel(a.value, 1.2, 1e-12, "ns/pair"));
  EXPECT_TRUE(a.met);
  const auto b = evaluate_target(targets[0], slow);
  EXPECT_TRUE(close_rel(b.value, 1.8, 1e-12, "ns/pair"));
  EXPECT_FALSE(b.met);
  EXPECT_FALSE(evaluate_target(targets[1], fast).has_data);
}

TEST(PerfTargets, SpeedupIsBaselineOverBenchmarkInTheSameRecord) {
  const auto targets = perf_targets_from_yaml(kTargets, "targets.yaml");
  const auto r = record("1", "c", 0, {{"cells", "n", {10, 11, 12}}, {"tree", "n", {99, 100, 101}}});
  const auto s = evaluate_target(targets[1], r);
  EXPECT_TRUE(s.has_data);
  EXPECT_TRUE(close_rel(s.value, 100.0 / 11.0, 1e-12, "speedup"));
  EXPECT_TRUE(s.met);
  const auto r2 =
      record("1", "c", 0, {{"cells", "n", {20, 21, 22}}, {"tree", "n", {99, 100, 101}}});
  EXPECT_FALSE(evaluate_target(targets[1], r2).met);  // 100 / 21 < 8
}

TEST(PerfTargets, RepositoryTargetsFileParses) {
  const auto t = read_perf_targets(std::string(SHOCKBENCH_SOURCE_DIR) + "/perf/targets.yaml");
  EXPECT_GE(t.size(), 4u);
  bool kernel = false;
  for (const auto& x : t) kernel = kernel || x.benchmark == "kernel_value_gradient/cubic/3D";
  EXPECT_TRUE(kernel);
}

}  // namespace
}  // namespace shockbench::perf
