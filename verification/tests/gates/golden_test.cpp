// The golden comparison itself: tolerances, integers, and keys on one side only.

#include <gtest/gtest.h>

#include <shockbench/verification/gates/golden.hpp>

namespace shockbench::verification {
namespace {

TEST(GoldenCompare, NumbersAgreeWithinTheToleranceAndIntegersExactly) {
  const auto stored =
      nlohmann::json::parse(R"({"steps": 100, "errors": {"rho": {"L1": 1.0e-3}}, "status": "ok"})");
  auto now = stored;
  EXPECT_TRUE(compare_golden(stored, now).empty());
  now["errors"]["rho"]["L1"] = 1.0e-3 * (1 + 5e-10);
  EXPECT_TRUE(compare_golden(stored, now, 1e-9).empty()) << "5e-10 relative is inside 1e-9";
  now["errors"]["rho"]["L1"] = 1.0e-3 * (1 + 2e-9);
  const auto d = compare_golden(stored, now, 1e-9);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "/errors/rho/L1");
  now = stored;
  now["steps"] = 101;
  ASSERT_EQ(compare_golden(stored, now).size(), 1u);
  EXPECT_EQ(compare_golden(stored, now)[0].key, "/steps");
}

TEST(GoldenCompare, AKeyOnOneSideOnlyIsADifference) {
  const auto stored = nlohmann::json::parse(R"({"metrics": {"a": 1.5, "b": 2.5}})");
  const auto now = nlohmann::json::parse(R"({"metrics": {"a": 1.5, "c": 2.5}})");
  const auto d = compare_golden(stored, now);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key, "/metrics/b");
  EXPECT_EQ(d[0].now, "(absent)");
  EXPECT_EQ(d[1].key, "/metrics/c");
  EXPECT_EQ(d[1].stored, "(absent)");
}

TEST(GoldenCompare, ValuesNearZeroUseTheAbsoluteFloor) {
  const auto stored = nlohmann::json::parse(R"({"mass": 0.0})");
  EXPECT_TRUE(compare_golden(stored, nlohmann::json::parse(R"({"mass": 1e-15})")).empty());
  EXPECT_FALSE(compare_golden(stored, nlohmann::json::parse(R"({"mass": 1e-12})")).empty());
}

}  // namespace
}  // namespace shockbench::verification
