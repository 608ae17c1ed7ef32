#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/verification/norms/errors_file.hpp>

namespace shockbench::verification {
namespace {

ErrorRow sample_row() {
  ErrorRow r;
  r.case_name = "sod";
  r.variant = "standard";
  r.dim = 1;
  r.resolution = 400;
  r.field = "rho";
  r.weighting = "volume";
  r.profile = "particles";
  r.mask = "none";
  r.n = 450;
  r.h_mean = 1.0 / 3.0;  // needs all 17 digits to survive the round trip
  r.L1 = 1.2345678901234567e-3;
  r.L2 = 2e-3;
  r.Linf = 0.1;
  r.time = 0.2;
  r.steps = 321;
  r.wall_s = 1.5;
  return r;
}

TEST(ErrorsFile, JsonRoundTripKeepsEveryFieldExactly) {
  const auto dir = std::filesystem::temp_directory_path() / "shockbench_errors_test";
  std::filesystem::remove_all(dir);
  write_errors_files(dir, {sample_row()});
  const auto rows = read_errors_file(dir);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].h_mean, 1.0 / 3.0);
  EXPECT_EQ(rows[0].L1, 1.2345678901234567e-3);
  EXPECT_EQ(rows[0].weighting, "volume");
  EXPECT_EQ(rows[0].steps, 321u);
  std::ifstream csv(dir / "errors.csv");
  std::string header, line;
  std::getline(csv, header);
  std::getline(csv, line);
  EXPECT_EQ(header.substr(0, 20), "case,variant,dim,res");
  EXPECT_EQ(line.substr(0, 22), "sod,standard,1,400,rho");
  std::filesystem::remove_all(dir);
}

// Splits one CSV line by RFC 4180 (quoted fields, doubled quotes): the oracle for the writer.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

TEST(ErrorsFile, CsvQuotesAMaskWithCommasSoEveryRowKeepsItsColumns) {
  ErrorRow r = sample_row();
  r.mask = "x in [-0.4, 0.4]; jumps \"3h\"";
  const std::string csv = errors_csv({r});
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string line =
      csv.substr(header.size() + 1, csv.find('\n', header.size() + 1) - header.size() - 1);
  const auto names = split_csv(header), fields = split_csv(line);
  ASSERT_EQ(fields.size(), names.size()) << line;
  EXPECT_EQ(fields[7], r.mask);
  EXPECT_EQ(names[7], "mask");
  EXPECT_EQ(fields[10], "0.0012345678901234567");
}

TEST(ErrorsFile, MissingOrMalformedFileNamesIt) {
  const auto dir = std::filesystem::temp_directory_path() / "shockbench_errors_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "errors.json") << "[{\"case\": 1";
  try {
    read_errors_file(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("errors.json"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(read_errors_file(dir), std::runtime_error);
}

}  // namespace
}  // namespace shockbench::verification
