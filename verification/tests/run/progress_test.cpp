#include <cstdio>

#include <gtest/gtest.h>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/verification/run/progress.hpp>

namespace shockbench::verification {
namespace {

TEST(ProgressLine, EtaScalesElapsedTimeByTheSimulatedTimeLeft) {
  // 10 s for the first quarter of [0, 0.2] leaves 30 s.
  EXPECT_TRUE(shockbench::testing::close_rel(ProgressLine::eta_seconds(10, 0, 0.05, 0.2), 30, 1e-12,
                                             "ETA"));
  EXPECT_EQ(ProgressLine::eta_seconds(10, 0, 0, 0.2), 0.0);  // no progress yet: no estimate
}

TEST(ProgressLine, LineNamesStepTimeStepParticlesAndEta) {
  const std::string line = ProgressLine::format("sod 1D", 42, 0.125, 2.5e-4, 800, 3.2);
  EXPECT_EQ(line, "sod 1D  step 42  t 0.125  dt 2.500e-04  N 800  ETA 4 s");
}

TEST(ProgressLine, StaysSilentWhenTheStreamIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine progress("x", 1.0, false, f);
    EXPECT_FALSE(progress.enabled());
    progress.update(1, 0.5, 0.1, 10);
  }
  EXPECT_EQ(std::ftell(f), 0);
  std::fclose(f);
}

}  // namespace
}  // namespace shockbench::verification
