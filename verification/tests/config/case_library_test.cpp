#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <shockbench/verification/config/case_library.hpp>

namespace shockbench::verification {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(CaseLibrary, EmbeddedCasesAndTheVariantsTheIssueNames) {
  const auto library = CaseLibrary::embedded();
  for (const char* c : {"sod", "sedov", "noh"}) EXPECT_TRUE(contains(library.case_names(), c)) << c;
  for (const char* v : {"standard", "monaghan92", "balsara", "cullen-dehnen", "wendland-c4",
                        "quintic", "fixed-h", "no-conductivity"}) {
    EXPECT_TRUE(contains(library.variant_names(), v)) << v;
    EXPECT_FALSE(library.variant_description(v).empty()) << v;
  }
  auto sod = library.case_parameters("sod");
  EXPECT_EQ(sod.number("Case", "end_time", Range::positive()), 0.2);
  auto standard = library.variant_parameters("standard");
  EXPECT_EQ(standard.text("Scheme", "viscosity_switch"), "morris_monaghan");
}

TEST(CaseLibrary, UnknownNamesListTheKnownOnes) {
  const auto library = CaseLibrary::embedded();
  try {
    library.case_parameters("sodd");
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: noh, sedov, sod"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(library.variant_parameters("fastest"), ParameterError);
}

TEST(CaseLibrary, AFolderOfCasesReplacesTheEmbeddedOnes) {
  const auto dir = std::filesystem::temp_directory_path() / "shockbench_cases_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tube.yaml") << "Case:\n  problem: sod\n";
  const auto library = CaseLibrary::from_directory(dir);
  EXPECT_EQ(library.case_names(), std::vector<std::string>{"tube"});
  EXPECT_TRUE(contains(library.variant_names(), "standard"));  // embedded variants kept
  std::filesystem::remove(dir / "tube.yaml");
  EXPECT_THROW(CaseLibrary::from_directory(dir), ParameterError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shockbench::verification
