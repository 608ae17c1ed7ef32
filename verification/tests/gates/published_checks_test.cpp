#include <gtest/gtest.h>

#include <shockbench/verification/gates/published_checks.hpp>

namespace shockbench::verification {
namespace {

TEST(PublishedChecks, ToleranceIsTheRoundingOfThePrintedDigits) {
  const auto checks = run_published_checks();
  ASSERT_GT(checks.size(), 30u);
  for (const auto& c : checks) {
    EXPECT_TRUE(c.pass()) << c.solution << " " << c.quantity << ": " << c.computed << " vs "
                          << c.published;
    // No row may be looser than 0.3% (Toro's three-digit p* of test 2 is the loosest).
    EXPECT_LE(c.tolerance, 3e-3) << c.quantity;
    EXPECT_FALSE(c.source.empty()) << c.quantity;
  }
  // 0.30313 is printed to 5 decimals: half a unit is 5e-6 absolute.
  EXPECT_DOUBLE_EQ(checks[0].tolerance, 5e-6 / 0.30313);
}

TEST(PublishedChecks, AFailingRowIsReportedAsFail) {
  PublishedCheck c{"riemann", "x", "src", 1.0, 1.01, 1e-3, ""};
  EXPECT_FALSE(c.pass());
  const std::string table = format_published_checks({c});
  EXPECT_NE(table.find("FAIL"), std::string::npos);
  EXPECT_NE(table.find("1 failed"), std::string::npos);
}

}  // namespace
}  // namespace shockbench::verification
