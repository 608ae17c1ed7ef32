#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <shockbench/solver/stepping/conservation_log.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> numbers_of(const std::string& row) {
  std::vector<double> values;
  std::stringstream s(row);
  for (std::string cell; std::getline(s, cell, ',');) values.push_back(std::stod(cell));
  return values;
}

TEST(ConservationLog, WritesHeaderAndFlushesEachRow) {
  const auto path = std::filesystem::temp_directory_path()
                    / ("shockbench_conservation_log_" + std::to_string(::getpid()) + ".csv");
  ConservedTotals<2> initial;
  initial.mass = 2.0;
  initial.momentum = Vec<2>(0.0, 0.0);
  initial.thermal = 4.0;  // momentum scale sqrt(2 * 2 * 4) = 4
  {
    ConservationLog<2> log(path, initial);
    log.record(0, 0.0, 0.001, initial);
    ConservedTotals<2> later = initial;
    later.mass = 2.0 + 2e-12;
    later.momentum = Vec<2>(0.4, 0.0);
    later.kinetic = 0.5;
    later.thermal = 3.0;
    log.record(10, 0.0125, 0.00125, later);
    // Flushed: readable before the log is closed.
    const auto open_lines = lines_of(path);
    ASSERT_EQ(open_lines.size(), 3u);
    log.close();
    log.close();  // idempotent
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "step,time,dt,mass,momentum_x,momentum_y,kinetic_energy,thermal_energy,total_energy,"
            "mass_error,momentum_x_error,momentum_y_error,energy_error");
  const auto first = numbers_of(lines[1]);
  ASSERT_EQ(first.size(), 13u);
  EXPECT_EQ(first[0], 0.0);
  EXPECT_EQ(first[3], 2.0);
  for (std::size_t c = 9; c < 13; ++c) EXPECT_EQ(first[c], 0.0) << "column " << c;
  const auto second = numbers_of(lines[2]);
  ASSERT_EQ(second.size(), 13u);
  EXPECT_EQ(second[0], 10.0);
  EXPECT_EQ(second[1], 0.0125);  // 17 digits: round-trip exact
  EXPECT_EQ(second[2], 0.00125);
  EXPECT_EQ(second[8], 3.5);
  EXPECT_TRUE(close_abs(second[9], 1e-12, 1e-16, "mass error column"));
  EXPECT_TRUE(close_abs(second[10], 0.1, 1e-15, "momentum x error column"));
  EXPECT_TRUE(close_abs(second[12], -0.125, 1e-15, "energy error column"));
  std::filesystem::remove(path);
}

// A restart keeps the rows up to its snapshot's step verbatim and drops a line a kill tore; the
// log it then writes continues them.
TEST(ConservationLog, RowsThroughAStepAreKeptVerbatimAndATornLineIsDropped) {
  const auto path = std::filesystem::temp_directory_path() / "shockbench_log_rows.csv";
  {
    std::ofstream f(path);
    f << ConservationLog<1>::header() << "\n0,0,0,a\n1,0.5,0.5,b\n2,1,0.5,c\n3,1.5,0.";
  }
  EXPECT_EQ(ConservationLog<1>::rows_through(path, 1), "0,0,0,a\n1,0.5,0.5,b\n");
  EXPECT_EQ(ConservationLog<1>::rows_through(path, 7), "0,0,0,a\n1,0.5,0.5,b\n2,1,0.5,c\n");
  EXPECT_THROW(ConservationLog<2>::rows_through(path, 1), std::runtime_error);  // another header
  {
    ConservationLog<1> log(path, ConservedTotals<1>{}, "0,0,0,a\n");
    log.close();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), ConservationLog<1>::header() + "\n0,0,0,a\n");
  {
    std::ofstream f(path);
    f << ConservationLog<1>::header() << "\nx,0,0\n";
  }
  EXPECT_THROW(ConservationLog<1>::rows_through(path, 1), std::runtime_error);  // not a step
  std::filesystem::remove(path);
}

TEST(ConservationLog, ThrowsNamingAnUnwritablePath) {
  const std::filesystem::path path = "/nonexistent-directory/log.csv";
  try {
    ConservationLog<1> log(path, ConservedTotals<1>{});
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nonexistent-directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace shockbench::solver
