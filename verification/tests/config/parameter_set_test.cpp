#include <string>

#include <gtest/gtest.h>

#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {
namespace {

const char* kCase = R"(
Case:
  end_time: 0.2
  ladder: [100, 200, 400]
Scheme:
  kernel: cubic
  cfl: 0.3
  conductivity: true
)";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParameterSet, ReadsTypedValuesListsAndDefaults) {
  auto p = ParameterSet::from_yaml(kCase, "sod.yaml");
  EXPECT_EQ(p.number("Case", "end_time", Range::positive()), 0.2);
  EXPECT_EQ(p.numbers("Case", "ladder", Range::positive()), (std::vector<double>{100, 200, 400}));
  EXPECT_EQ(p.choice("Scheme", "kernel", {"cubic", "quintic"}), "cubic");
  EXPECT_TRUE(p.flag("Scheme", "conductivity"));
  EXPECT_EQ(p.number("Scheme", "cfl", Range::open(0, 1)), 0.3);
  EXPECT_EQ(p.number("Scheme", "alpha", Range::non_negative(), 1.0), 1.0);  // default recorded
  EXPECT_NO_THROW(p.check_all_used());
  const auto resolved = p.resolved();
  EXPECT_NE(std::find(resolved.begin(), resolved.end(),
                      std::pair<std::string, std::string>("Scheme:alpha", "1")),
            resolved.end());
}

TEST(ParameterSet, OverrideWinsAndChangesTheHash) {
  auto p = ParameterSet::from_yaml(kCase, "sod.yaml");
  const std::string before = p.hash();
  p.set_override("Scheme:cfl=0.2");
  EXPECT_EQ(p.number("Scheme", "cfl", Range::open(0, 1)), 0.2);
  EXPECT_NE(p.hash(), before);
}

TEST(ParameterSet, ErrorsNameTheFileTheKeyAndTheAllowedRange) {
  auto p = ParameterSet::from_yaml(kCase, "sod.yaml");
  p.set_override("Scheme:cfl=1.5");
  const std::string range = message_of([&] { p.number("Scheme", "cfl", Range::open(0, 1)); });
  EXPECT_NE(range.find("--set"), std::string::npos) << range;
  EXPECT_NE(range.find("Scheme:cfl"), std::string::npos) << range;
  EXPECT_NE(range.find("(0, 1)"), std::string::npos) << range;

  const std::string choice = message_of([&] { p.choice("Scheme", "kernel", {"quintic"}); });
  EXPECT_NE(choice.find("sod.yaml"), std::string::npos) << choice;
  EXPECT_NE(choice.find("allowed: quintic"), std::string::npos) << choice;

  const std::string missing = message_of([&] { p.number("Case", "start", Range::positive()); });
  EXPECT_NE(missing.find("Case:start is missing"), std::string::npos) << missing;

  p.set_override("Scheme:cfll=0.1");
  p.numbers("Case", "ladder", Range::positive());
  p.number("Case", "end_time", Range::positive());
  p.flag("Scheme", "conductivity");
  const std::string unknown = message_of([&] { p.check_all_used(); });
  EXPECT_NE(unknown.find("unknown key Scheme:cfll"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("cfl"), std::string::npos) << unknown;
}

TEST(ParameterSet, MalformedInputIsAParameterError) {
  EXPECT_THROW(ParameterSet::from_yaml("Case: [1, 2", "bad.yaml"), ParameterError);
  EXPECT_THROW(ParameterSet::from_yaml("- 1\n- 2\n", "list.yaml"), ParameterError);
  auto p = ParameterSet::from_yaml("Case:\n  n: 2.5\n  word: abc\n", "c.yaml");
  EXPECT_THROW(p.integer("Case", "n", Range::positive()), ParameterError);
  EXPECT_THROW(p.number("Case", "word", Range::positive()), ParameterError);
  EXPECT_THROW(p.set_override("Scheme.cfl=1"), ParameterError);
  EXPECT_THROW(p.set_override("Scheme:cfl"), ParameterError);
}

}  // namespace
}  // namespace shockbench::verification
