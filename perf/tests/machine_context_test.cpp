// The context of a performance record: CPU model and load average parsed from known /proc
// contents, git state outside a repository, and finding the suites.

#include <string>

#include "support/perf_test_records.hpp"
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <shockbench/perf/machine_context.hpp>
#include <shockbench/perf/suites.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::TemporaryFolder;
using shockbench::testing::write_text;

TEST(MachineContext, CpuModelFromCpuinfo) {
  const std::string x86 =
      "processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\n"
      "model name\t: AMD EPYC 7763 64-Core Processor\nstepping\t: 1\n\n"
      "processor\t: 1\nmodel name\t: AMD EPYC 7763 64-Core Processor\n";
  EXPECT_EQ(cpu_model_from_cpuinfo(x86), "AMD EPYC 7763 64-Core Processor");
  EXPECT_EQ(cpu_model_from_cpuinfo("processor : 0\nHardware : BCM2835\n"), "BCM2835");
  EXPECT_EQ(cpu_model_from_cpuinfo("processor : 0\n"), "unknown");
}

TEST(MachineContext, LoadAverageFromLoadavg) {
  // /proc/loadavg: three averages, running/total tasks, last pid (proc(5)).
  const auto l = load_average_from_text("0.52 7.58 12.25 3/467 12345\n");
  ASSERT_TRUE(l.has_value());
  EXPECT_TRUE(close_abs((*l)[0], 0.52, 0.0, "1 min"));
  EXPECT_TRUE(close_abs((*l)[1], 7.58, 0.0, "5 min"));
  EXPECT_TRUE(close_abs((*l)[2], 12.25, 0.0, "15 min"));
  EXPECT_FALSE(load_average_from_text("garbage").has_value());
}

TEST(MachineContext, GitStateOutsideARepositoryIsUnknown) {
  TemporaryFolder dir("perf_git");
  const GitState g = read_git_state(dir.path);
  EXPECT_EQ(g.commit, "unknown");
  EXPECT_FALSE(g.dirty);
}

TEST(MachineContext, UtcTimeHasTheRecordForm) {
  const std::string t = utc_now_iso8601();
  ASSERT_EQ(t.size(), 20u);
  EXPECT_EQ(t[10], 'T');
  EXPECT_EQ(t[19], 'Z');
}

void make_executable(const std::filesystem::path& p, bool executable) {
  write_text(p, "#!/bin/sh\nexit 0\n");
  ::chmod(p.c_str(), executable ? 0755 : 0644);
}

TEST(PerfSuites, FindsExecutableBenchSuitesControlFirst) {
  TemporaryFolder dir("perf_suites");
  make_executable(dir.path / "bench_kernels", true);
  make_executable(dir.path / "bench_control", true);
  make_executable(dir.path / "bench_reference", true);
  make_executable(dir.path / "bench_notes", false);  // not executable: not a suite
  make_executable(dir.path / "shockbench", true);    // not bench_*
  const auto found = find_benchmark_suites(dir.path);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].name, "control");
  EXPECT_EQ(found[1].name, "kernels");
  EXPECT_EQ(found[2].name, "reference");

  const auto some = select_suites(found, {"reference"});
  ASSERT_EQ(some.size(), 2u);  // the control always joins
  EXPECT_EQ(some[0].name, "control");
  EXPECT_EQ(some[1].name, "reference");
  try {
    select_suites(found, {"loops"});
    FAIL() << "unknown suite accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--suites: 'loops' not found (found: control, kernels, "
                                         "reference)"),
              std::string::npos)
        << e.what();
  }
  const std::vector<BenchmarkSuite> no_control{found[1]};
  EXPECT_THROW(select_suites(no_control, {}), std::invalid_argument);
}

TEST(PerfSuites, GoogleBenchmarkArgumentsKeepRepetitions) {
  BenchmarkRunOptions o;
  o.repetitions = 7;
  o.filter = "cubic/3D";
  o.min_time = 0.25;
  const auto args = suite_arguments(o, "/tmp/out.json");
  const std::vector<std::string> expected{
      "--benchmark_repetitions=7",     "--benchmark_display_aggregates_only=true",
      "--benchmark_out=/tmp/out.json", "--benchmark_out_format=json",
      "--benchmark_filter=cubic/3D",   "--benchmark_min_time=0.25"};
  EXPECT_EQ(args, expected);
}

}  // namespace
}  // namespace shockbench::perf
