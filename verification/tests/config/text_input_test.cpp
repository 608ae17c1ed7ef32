#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include <shockbench/verification/config/text_input.hpp>

namespace shockbench::verification {
namespace {

TEST(ParseNumber, AcceptsPlainScientificAndSignedForms) {
  EXPECT_EQ(parse_number("1.5", "x"), 1.5);
  EXPECT_EQ(parse_number(" -2e-3 ", "x"), -2e-3);
  EXPECT_EQ(parse_number("+4", "x"), 4.0);
}

TEST(ParseNumber, RejectsTrailingTextEmptyAndNonFinite) {
  for (const char* bad : {"1.5x", "", "abc", "nan", "inf", "1,5"}) {
    try {
      parse_number(bad, "--gamma");
      FAIL() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--gamma"), std::string::npos) << e.what();
    }
  }
}

TEST(ParseTriple, ReadsThreeNumbersAndRejectsOtherCounts) {
  const auto t = parse_triple("1,0,0.1", "--left", "RHO,U,P");
  EXPECT_EQ(t[0], 1.0);
  EXPECT_EQ(t[1], 0.0);
  EXPECT_EQ(t[2], 0.1);
  EXPECT_THROW(parse_triple("1,0", "--left", "RHO,U,P"), std::invalid_argument);
  EXPECT_THROW(parse_triple("1,0,1,2", "--left", "RHO,U,P"), std::invalid_argument);
  EXPECT_THROW(parse_triple("1,,1", "--left", "RHO,U,P"), std::invalid_argument);
}

TEST(ReadPositions, SkipsCommentsAndNamesTheBadLine) {
  const auto path = std::filesystem::temp_directory_path() / "shockbench_positions_test.txt";
  {
    std::ofstream out(path);
    out << "# x\n0.25\n\n-0.5\n";
  }
  const auto xs = read_positions(path.string());
  ASSERT_EQ(xs.size(), 2u);
  EXPECT_EQ(xs[0], 0.25);
  EXPECT_EQ(xs[1], -0.5);
  {
    std::ofstream out(path);
    out << "0.1\nzero\n";
  }
  try {
    read_positions(path.string());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_positions(path.string()), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::verification
