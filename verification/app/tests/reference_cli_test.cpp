// Round trips through `shockbench reference`: the CSV parses and matches the library to the
// printed 17 digits, the JSON carries every documented key, and bad input gives exit status 2,
// one line on stderr naming the option, and nothing on stdout.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/reference/riemann.hpp>
#include <shockbench/reference/sedov.hpp>

namespace shockbench::testing {
namespace {

namespace ref = shockbench::reference;

std::vector<std::vector<std::string>> parse_csv(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

const char* kSod = "riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2";

TEST(ReferenceCli, RiemannCsvHasOneRowPerCellCentreAndMatchesTheLibrary) {
  const auto r =
      run_shockbench(std::string("reference ") + kSod + " --xmin -0.5 --xmax 0.5 --points 50");
  ASSERT_EQ(r.status, 0) << r.err;
  std::string header;
  const auto rows = parse_csv(r.out, header);
  EXPECT_EQ(header, "x,rho,u,p,e");
  ASSERT_EQ(rows.size(), 50u);
  const ref::RiemannSolution exact({1.4, {1, 0, 1}, {0.125, 0, 0.1}, 0.0});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 5u);
    const double x = std::stod(rows[i][0]);
    EXPECT_DOUBLE_EQ(x, -0.5 + (double(i) + 0.5) / 50.0);
    const auto s = exact.state(x, 0.2);
    EXPECT_EQ(std::stod(rows[i][1]), s.rho);  // 17 digits round-trip exactly
    EXPECT_EQ(std::stod(rows[i][2]), s.u);
    EXPECT_EQ(std::stod(rows[i][3]), s.p);
    EXPECT_EQ(std::stod(rows[i][4]), s.e);
  }
}

TEST(ReferenceCli, RiemannJsonCarriesStarStateWavesAndSamplesAtGivenPositions) {
  const auto r = run_shockbench(std::string("reference ") + kSod + " --at - --format json",
                                "0.1\n-0.3\n# comment\n0.45\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"p_star", "u_star", "rho_star_left", "rho_star_right", "left_wave",
                          "right_wave", "vacuum", "samples"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["left_wave"], "rarefaction");
  EXPECT_EQ(j["right_wave"], "shock");
  EXPECT_EQ(j["vacuum"], false);
  ASSERT_EQ(j["samples"].size(), 3u);
  EXPECT_EQ(j["samples"][1]["x"].get<double>(), -0.3);  // the given order is kept
  for (const char* key : {"x", "rho", "u", "p", "e"}) EXPECT_TRUE(j["samples"][0].contains(key));
}

TEST(ReferenceCli, ObliqueJsonMatchesTheLibraryInDegrees) {
  const auto r = run_shockbench("reference oblique --mach 3 --theta 20");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"beta_deg", "theta_deg", "theta_max_deg", "beta_at_theta_max_deg",
                          "theta_sonic_deg", "p2_p1", "rho2_rho1", "T2_T1", "mach2", "p02_p01"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const ref::ObliqueShock shock(3.0, 1.4);
  EXPECT_DOUBLE_EQ(j["beta_deg"].get<double>(),
                   ref::degrees(shock.beta_from_theta(ref::radians(20.0))));
  EXPECT_DOUBLE_EQ(j["theta_deg"].get<double>(), 20.0);
}

TEST(ReferenceCli, SedovWritesInfiniteCentralEnergyAsInfInCsvAndNullInJson) {
  const std::string base =
      "reference sedov --geometry spherical --gamma 1.4 --energy 0.851072 --rho0 1 --t 1 --at -";
  const auto csv = run_shockbench(base, "0\n0.5\n");
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::string header;
  const auto rows = parse_csv(csv.out, header);
  EXPECT_EQ(header, "r,rho,u,p,e");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][4], "inf");
  const auto js = run_shockbench(base + " --format json", "0\n0.5\n");
  ASSERT_EQ(js.status, 0) << js.err;
  const auto j = nlohmann::json::parse(js.out);
  EXPECT_TRUE(j["samples"][0]["e"].is_null());
  EXPECT_TRUE(std::isfinite(j["samples"][0]["p"].get<double>()));
  for (const char* key : {"r_shock", "alpha", "rho_shock", "u_shock", "p_shock", "samples"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const ref::SedovSolution exact({ref::Geometry::spherical, 1.4, 0.851072, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(j["r_shock"].get<double>(), exact.shock_radius(1.0));
}

TEST(ReferenceCli, NohJsonGivesTheShockRadiusAndPostShockDensity) {
  const auto r = run_shockbench(
      "reference noh --geometry cylindrical --gamma 1.6666666666666667 --t 0.6 --rmax 1 "
      "--points 10 --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["r_shock"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(j["rho_shock"].get<double>(), 16.0, 1e-9);
  EXPECT_EQ(j["samples"].size(), 10u);
}

struct BadInput {
  const char* arguments;
  const char* names;  // what the one-line message must mention
};

class ReferenceCliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ReferenceCliBadInput, ExitsTwoWithOneLineNamingTheOptionAndNoOutput) {
  const auto r = run_shockbench(std::string("reference ") + GetParam().arguments);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().names), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ReferenceCliBadInput,
    ::testing::Values(
        BadInput{"riemann --gamma 1 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
                 "--xmax 1 --points 5",
                 "gamma"},
        BadInput{"riemann --gamma 1.4 --left -1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
                 "--xmax 1 --points 5",
                 "left"},
        BadInput{"riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
                 "--xmax 1 --points 0",
                 "--points"},
        BadInput{"riemann --gamma 1.4 --left 1,0 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
                 "--xmax 1 --points 5",
                 "--left"},
        BadInput{"riemann --gamma abc --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
                 "--xmax 1 --points 5",
                 "--gamma"},
        BadInput{"riemann --gamma 1.4 --left 1,0,1 --right 0.125,0,0.1 --x0 0 --t 0.2 --xmin -1 "
                 "--xmax 1 --points 5 --format xml",
                 "--format"},
        BadInput{"oblique --mach 2 --theta 25", "detached"},
        BadInput{"oblique --mach 0.8 --theta 5", "M"}, BadInput{"oblique --mach 3", "--theta"},
        BadInput{"sedov --geometry conical --gamma 1.4 --energy 1 --rho0 1 --t 1 --rmax 1 "
                 "--points 4",
                 "geometry"},
        BadInput{"sedov --geometry spherical --gamma 1.4 --energy -1 --rho0 1 --t 1 --rmax 1 "
                 "--points 4",
                 "energy"},
        BadInput{"noh --geometry planar --gamma 1.4 --t 0.6 --rmax 1 --points 4 --u0 1", "u0"},
        BadInput{"noh --geometry planar --gamma 1.4 --t 0.6 --rmax 1 --points 4 --bogus 1",
                 "--bogus"}));

}  // namespace
}  // namespace shockbench::testing

namespace shockbench::testing {
namespace {

TEST(ReferenceCli, CheckReproducesEveryPublishedValueAndSaysSo) {
  const auto r = run_shockbench("reference check");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Toro test 5 p*"), std::string::npos);
}

}  // namespace
}  // namespace shockbench::testing
