// The verdict logic of `perf compare` on synthetic records with known answers: five repetitions
// each, so complete separation of the samples gives the exact two-sided p = 2 / C(10, 5) = 2/252
// (< 0.05), while interleaved samples give large p.

#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/perf_test_records.hpp"
#include <gtest/gtest.h>

#include <shockbench/perf/compare.hpp>
#include <shockbench/perf/compare_report.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;
using shockbench::testing::record;
using shockbench::testing::SyntheticBenchmark;

const std::vector<double> base_samples{100, 101, 102, 103, 104};

std::vector<double> scaled(const std::vector<double>& v, double f) {
  std::vector<double> out;
  for (double x : v) out.push_back(x * f);
  return out;
}

std::vector<SyntheticBenchmark> controls(double f) {
  return {{"control/triad", "control", scaled({4, 4.1, 3.9, 4.05, 3.95}, f)},
          {"control/dependent_lcg", "control", scaled({9, 9.1, 8.9, 9.05, 8.95}, f)}};
}

PerfRecord with(const std::string& at, std::vector<SyntheticBenchmark> code, double machine = 1.0) {
  auto all = controls(machine);
  for (auto& b : code) all.push_back(b);
  return record(at, "c-" + at, 0, all);
}

const BenchmarkComparison& row(const PerfComparison& c, const std::string& name) {
  for (const auto& r : c.rows) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no row " + name);
}

TEST(PerfCompare, VerdictRuleOnRatioAndP) {
  const CompareOptions o;  // threshold 5%, alpha 0.05
  EXPECT_EQ(judge(1.10, 0.01, o), Verdict::slower);
  EXPECT_EQ(judge(0.90, 0.01, o), Verdict::faster);
  EXPECT_EQ(judge(1.10, 0.05, o), Verdict::unchanged);   // p must be strictly below alpha
  EXPECT_EQ(judge(1.04, 0.001, o), Verdict::unchanged);  // significant but within the noise
  EXPECT_EQ(judge(0.96, 0.001, o), Verdict::unchanged);
  EXPECT_EQ(judge(1.0 + 0.05, 0.001, o), Verdict::unchanged);  // the threshold itself is noise
}

TEST(PerfCompare, SignificantSlowdownIsARegression) {
  const auto base = with("1", {{"k", "kernels", base_samples}});
  const auto next = with("2", {{"k", "kernels", scaled(base_samples, 1.10)}});
  const auto c = compare_records(base, next, {});
  const auto& r = row(c, "k");
  EXPECT_TRUE(close_rel(r.ratio, 1.10, 1e-12, "ratio of medians 112.2 / 102"));
  EXPECT_TRUE(close_rel(r.test.p_value, 2.0 / 252.0, 1e-12, "complete separation"));
  EXPECT_EQ(r.verdict, Verdict::slower);
  EXPECT_TRUE(c.has_regression());
  EXPECT_EQ(c.count(Verdict::slower), 1u);
}

TEST(PerfCompare, SignificantSpeedUpIsFaster) {
  const auto base = with("1", {{"k", "kernels", base_samples}});
  const auto next = with("2", {{"k", "kernels", scaled(base_samples, 0.8)}});
  const auto c = compare_records(base, next, {});
  EXPECT_EQ(row(c, "k").verdict, Verdict::faster);
  EXPECT_FALSE(c.has_regression());
}

TEST(PerfCompare, NoisySamplesBeyondTheThresholdAreUnchanged) {
  // Medians 150 and 160 (+6.7%), but the samples interleave: U1 = 8 of 25 (mean 12.5).
  const auto base = with("1", {{"k", "kernels", {100, 200, 100, 200, 150}}});
  const auto next = with("2", {{"k", "kernels", {110, 210, 115, 205, 160}}});
  const auto c = compare_records(base, next, {});
  const auto& r = row(c, "k");
  EXPECT_TRUE(close_rel(r.ratio, 160.0 / 150.0, 1e-12, "ratio"));
  EXPECT_TRUE(close_abs(r.test.u1, 8.0, 0.0, "U1"));
  EXPECT_GT(r.test.p_value, 0.05);
  EXPECT_EQ(r.verdict, Verdict::unchanged);
  EXPECT_FALSE(c.has_regression());
}

TEST(PerfCompare, TooFewRepetitionsCannotBeSignificant) {
  // Three against three: the smallest exact p is 2/20 = 0.1, so even a doubling is "unchanged".
  const auto base = with("1", {{"k", "kernels", {100, 101, 102}}});
  const auto next = with("2", {{"k", "kernels", {200, 201, 202}}});
  const auto c = compare_records(base, next, {});
  const auto& r = row(c, "k");
  EXPECT_FALSE(r.enough_repetitions);
  EXPECT_EQ(r.verdict, Verdict::unchanged);
  EXPECT_TRUE(close_rel(r.test.p_value, 0.1, 1e-12, "p = 2/20"));
}

TEST(PerfCompare, ControlTimeIsTheGeometricMeanOfTheControlMedians) {
  // Medians 4 and 9: geometric mean 6.
  const auto r = with("1", {});
  EXPECT_TRUE(close_rel(control_time(r, PerfMetric::cpu_time), 6.0, 1e-12, "sqrt(4 * 9)"));
  // real_time of the synthetic records is twice the cpu time: sqrt(8 * 18) = 12.
  EXPECT_TRUE(close_rel(control_time(r, PerfMetric::real_time), 12.0, 1e-12, "real_time"));
  const auto none = record("1", "c", 0, {{"k", "kernels", {1, 2}}});
  EXPECT_TRUE(std::isnan(control_time(none, PerfMetric::cpu_time)));
}

TEST(PerfCompare, UniformlySlowerMachineIsARegressionRawButNotNormalised) {
  // Everything, the control included, 20% slower: the code did not change, the machine did.
  const auto base = with("1", {{"k", "kernels", base_samples}}, 1.0);
  const auto next = with("2", {{"k", "kernels", scaled(base_samples, 1.2)}}, 1.2);
  const auto raw = compare_records(base, next, {});
  EXPECT_EQ(row(raw, "k").verdict, Verdict::slower);
  CompareOptions o;
  o.normalised = true;
  const auto norm = compare_records(base, next, o);
  const auto& r = row(norm, "k");
  EXPECT_TRUE(r.normalised);
  // Normalised medians: 102 / 6 on both sides.
  EXPECT_TRUE(close_rel(r.base.median, 102.0 / 6.0, 1e-12, "base / control"));
  EXPECT_TRUE(close_rel(r.ratio, 1.0, 1e-12, "normalised ratio"));
  EXPECT_EQ(r.verdict, Verdict::unchanged);
  EXPECT_FALSE(norm.has_regression());
}

TEST(PerfCompare, SlowerControlIsNeverARegressionOfTheCode) {
  const auto base = with("1", {{"k", "kernels", base_samples}}, 1.0);
  const auto next = with("2", {{"k", "kernels", base_samples}}, 2.0);
  const auto c = compare_records(base, next, {});
  EXPECT_EQ(row(c, "control/triad").verdict, Verdict::slower);
  EXPECT_TRUE(row(c, "control/triad").control);
  EXPECT_FALSE(c.has_regression());
  EXPECT_EQ(c.count(Verdict::slower), 0u);
  EXPECT_TRUE(close_rel(c.next_control_ns / c.base_control_ns, 2.0, 1e-12, "control ratio"));
}

TEST(PerfCompare, MissingAndFailedBenchmarksAreListed) {
  auto base = with("1", {{"old", "kernels", base_samples}, {"k", "kernels", base_samples}});
  auto next = with("2", {{"new", "kernels", base_samples}, {"k", "kernels", base_samples}});
  next.benchmarks.back().error = "pair count differs";
  next.benchmarks.back().cpu_time_ns.clear();
  const auto c = compare_records(base, next, {});
  ASSERT_EQ(c.only_in_base.size(), 1u);
  EXPECT_EQ(c.only_in_base[0], "old");
  ASSERT_EQ(c.only_in_next.size(), 1u);
  EXPECT_EQ(c.only_in_next[0], "new");
  ASSERT_EQ(c.failed.size(), 1u);
  EXPECT_EQ(c.failed[0], "k: pair count differs");
}

TEST(PerfCompare, OptionsOutOfRangeAndNormalisingWithoutControlThrow) {
  const auto a = with("1", {{"k", "kernels", base_samples}});
  CompareOptions o;
  o.threshold = 1.0;
  EXPECT_THROW(compare_records(a, a, o), std::invalid_argument);
  o = {};
  o.alpha = 0.0;
  EXPECT_THROW(compare_records(a, a, o), std::invalid_argument);
  o = {};
  o.normalised = true;
  const auto bare = record("1", "c", 0, {{"k", "kernels", base_samples}});
  EXPECT_THROW(compare_records(bare, bare, o), std::invalid_argument);
  EXPECT_THROW(parse_metric("wall"), std::invalid_argument);
}

TEST(PerfCompare, TextAndJsonSayTheSame) {
  const auto base = with("1", {{"k", "kernels", base_samples}});
  const auto next = with("2", {{"k", "kernels", scaled(base_samples, 1.10)}});
  const auto c = compare_records(base, next, {});
  const std::string text = comparison_text(c, base, next);
  EXPECT_NE(text.find("summary: 1 slower, 0 faster, 0 unchanged of 1 compared"), std::string::npos)
      << text;
  EXPECT_NE(text.find("REGRESSION"), std::string::npos) << text;
  const auto j = comparison_json(c, base, next);
  EXPECT_EQ(j["summary"]["slower"], 1);
  EXPECT_EQ(j["summary"]["regression"], true);
  bool found = false;
  for (const auto& b : j["benchmarks"]) {
    if (b["name"] != "k") continue;
    found = true;
    EXPECT_EQ(b["verdict"], "slower");
    EXPECT_TRUE(close_abs(b["base"]["median"].get<double>(), 102.0, 1e-12, "base median"));
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(format_duration_ns(812), "812 ns");
  EXPECT_EQ(format_duration_ns(8030), "8.03 us");
  EXPECT_EQ(format_duration_ns(1.25e9), "1.25 s");
}

}  // namespace
}  // namespace shockbench::perf
