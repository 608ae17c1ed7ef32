#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

// Brute-force neighbour statistics of a lattice in a fully periodic box: the smallest separation
// over all pairs, the smallest over pairs whose minimum image crosses a face, and the number of
// neighbours of each particle within (1 + 1e-9) * nn of it.
template <int Dim>
struct PairStats {
  double min_any = std::numeric_limits<double>::infinity();
  double min_across_face = std::numeric_limits<double>::infinity();
  std::size_t min_coordination = std::numeric_limits<std::size_t>::max();
  std::size_t max_coordination = 0;
};

template <int Dim>
PairStats<Dim> pair_stats(const Lattice<Dim>& lattice, double nn) {
  Box<Dim> box;
  box.lo = lattice.geometry.lo;
  box.hi = lattice.geometry.hi;
  box.periodic.fill(true);
  PairStats<Dim> s;
  const auto& x = lattice.positions;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::size_t coordination = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (i == j) continue;
      const Vec<Dim> direct = x[i] - x[j];
      const Vec<Dim> image = box.separation(x[i], x[j]);
      const double r = image.norm();
      s.min_any = std::min(s.min_any, r);
      if ((direct - image).norm() > 0.0) s.min_across_face = std::min(s.min_across_face, r);
      if (r < nn * (1.0 + 1e-9)) ++coordination;
    }
    s.min_coordination = std::min(s.min_coordination, coordination);
    s.max_coordination = std::max(s.max_coordination, coordination);
  }
  return s;
}

TEST(Lattice, CubicCountsSpacingsAndCellCentres) {
  const auto lat =
      make_lattice<3>(LatticeType::cubic, Vec<3>(0, 0, 0), Vec<3>(1.0, 0.5, 0.25), 0.05);
  const auto& g = lat.geometry;
  EXPECT_EQ(g.rows[0], 20u);
  EXPECT_EQ(g.rows[1], 10u);
  EXPECT_EQ(g.rows[2], 5u);
  ASSERT_EQ(lat.positions.size(), 1000u);
  EXPECT_EQ(g.count, 1000u);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(close_rel(g.row_spacing[k], 0.05, 1e-14, "spacing"));
  EXPECT_TRUE(close_rel(g.cell_volume, 0.05 * 0.05 * 0.05, 1e-13, "cell volume"));
  EXPECT_TRUE(close_rel(g.mean_spacing(), 0.05, 1e-13, "mean spacing"));
  // First particle half a spacing from the lower faces, last half a spacing from the upper.
  EXPECT_TRUE(close_abs(lat.positions.front()[0], 0.025, 1e-15, "first x"));
  EXPECT_TRUE(close_abs(lat.positions.front()[2], 0.025, 1e-15, "first z"));
  EXPECT_TRUE(close_abs(lat.positions.back()[0], 0.975, 1e-15, "last x"));
  EXPECT_TRUE(close_abs(lat.positions.back()[1], 0.475, 1e-15, "last y"));
  // Axis 0 fastest.
  EXPECT_TRUE(close_abs(lat.positions[1][0], 0.075, 1e-15, "second x"));
  EXPECT_TRUE(close_abs(lat.positions[20][1], 0.075, 1e-15, "row 2 y"));
}

TEST(Lattice, RoundsRowCountAndReportsActualSpacing) {
  const auto lat = make_lattice<2>(LatticeType::cubic, Vec<2>(-1, 0), Vec<2>(0, 1), 0.3);
  EXPECT_EQ(lat.geometry.rows[0], 3u);  // 1 / 0.3 = 3.33
  EXPECT_TRUE(close_rel(lat.geometry.row_spacing[1], 1.0 / 3.0, 1e-14, "actual spacing"));
  EXPECT_EQ(lat.positions.size(), 9u);
}

TEST(Lattice, HexagonalHasMeanSpacingAndSixNeighboursAtA) {
  const double delta = 0.1;
  const Vec<2> d = nominal_row_spacing<2>(LatticeType::close_packed, delta);
  const double a = delta * std::sqrt(2.0 / std::sqrt(3.0));
  EXPECT_TRUE(close_rel(d[0], a / 2, 1e-14, "hex dx"));
  EXPECT_TRUE(close_rel(d[1], a * std::sqrt(3.0) / 2, 1e-14, "hex dy"));
  // A region holding exactly 8 x 6 planes: the lattice is the ideal one.
  const auto lat = make_lattice_with_rows<2>(LatticeType::close_packed, Vec<2>(0, 0),
                                             Vec<2>(8 * d[0], 6 * d[1]), {8, 6});
  EXPECT_EQ(lat.positions.size(), 24u);
  EXPECT_TRUE(close_rel(lat.geometry.cell_volume, delta * delta, 1e-13, "hex cell area"));
  EXPECT_TRUE(close_rel(lat.geometry.nearest_neighbour_distance(), a, 1e-13, "hex nn"));
  const auto s = pair_stats(lat, a);
  EXPECT_TRUE(close_rel(s.min_any, a, 1e-12, "hex min separation"));
  EXPECT_EQ(s.min_coordination, 6u);
  EXPECT_EQ(s.max_coordination, 6u);
}

TEST(Lattice, FccHasMeanSpacingAndTwelveNeighboursAtA) {
  const double delta = 0.2;
  const auto lat = make_lattice<3>(LatticeType::close_packed, Vec<3>(0, 0, 0),
                                   Vec<3>::Constant(4 * delta * std::pow(2.0, -1.0 / 3.0)), delta);
  EXPECT_EQ(lat.geometry.rows[0], 4u);
  EXPECT_EQ(lat.positions.size(), 32u);  // 4^3 / 2
  const double a = delta * std::pow(2.0, 1.0 / 6.0);
  EXPECT_TRUE(close_rel(lat.geometry.cell_volume, delta * delta * delta, 1e-13, "fcc volume"));
  EXPECT_TRUE(close_rel(lat.geometry.nearest_neighbour_distance(), a, 1e-13, "fcc nn"));
  const auto s = pair_stats(lat, a);
  EXPECT_TRUE(close_rel(s.min_any, a, 1e-12, "fcc min separation"));
  EXPECT_EQ(s.min_coordination, 12u);
  EXPECT_EQ(s.max_coordination, 12u);
}

TEST(Lattice, BccHasMeanSpacingAndEightNeighboursAtRootThreeD) {
  const double delta = 0.2;
  const double d = delta * std::pow(2.0, -2.0 / 3.0);  // 4 d^3 = delta^3
  const auto lat =
      make_lattice<3>(LatticeType::body_centred, Vec<3>(0, 0, 0), Vec<3>::Constant(4 * d), delta);
  EXPECT_EQ(lat.geometry.rows[0], 4u);
  EXPECT_EQ(lat.positions.size(), 16u);  // 4^3 / 4
  EXPECT_TRUE(close_rel(lat.geometry.cell_volume, delta * delta * delta, 1e-13, "bcc volume"));
  const double nn = std::sqrt(3.0) * d;
  EXPECT_TRUE(close_rel(lat.geometry.nearest_neighbour_distance(), nn, 1e-13, "bcc nn"));
  const auto s = pair_stats(lat, nn);
  EXPECT_TRUE(close_rel(s.min_any, nn, 1e-12, "bcc min separation"));
  EXPECT_TRUE(close_rel(s.min_across_face, nn, 1e-12, "bcc across face"));
  EXPECT_EQ(s.min_coordination, 8u);
  EXPECT_EQ(s.max_coordination, 8u);
  // Its planes normal to x are one grid spacing apart, alternating corners and centres.
  std::set<long long> planes;
  for (const auto& x : lat.positions) planes.insert(std::llround(x[0] / d - 0.5));
  EXPECT_EQ(planes.size(), 4u);
}

TEST(Lattice, BodyCentredSquareIsTheSquareLatticeTurnedBy45Degrees) {
  const double delta = 0.1;
  const double d = delta / std::sqrt(2.0);  // 2 d^2 = delta^2
  const auto lat =
      make_lattice<2>(LatticeType::body_centred, Vec<2>(0, 0), Vec<2>(8 * d, 6 * d), delta);
  EXPECT_EQ(lat.positions.size(), 24u);
  EXPECT_TRUE(close_rel(lat.geometry.cell_volume, delta * delta, 1e-13, "volume"));
  const auto s = pair_stats(lat, delta);
  EXPECT_TRUE(close_rel(s.min_any, delta, 1e-12, "nearest neighbours at delta"));
  EXPECT_EQ(s.min_coordination, 4u);
  EXPECT_EQ(s.max_coordination, 4u);
  EXPECT_EQ(parse_lattice("body_centred"), LatticeType::body_centred);
  EXPECT_EQ(to_string(LatticeType::body_centred), "body_centred");
}

TEST(Lattice, PeriodicTilingIsSeamless) {
  // Anisotropic rounding: the spacing is L/rows per axis; across every periodic face the closest
  // pair is exactly one (actual) nearest-neighbour distance, never closer.
  const auto cubic = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1.0, 0.7), 0.09);
  const double nn_c = cubic.geometry.nearest_neighbour_distance();
  const auto sc = pair_stats(cubic, nn_c);
  EXPECT_TRUE(close_rel(sc.min_across_face, nn_c, 1e-12, "cubic across face"));
  EXPECT_TRUE(close_rel(sc.min_any, nn_c, 1e-12, "cubic any"));
  EXPECT_EQ(sc.min_coordination, sc.max_coordination);

  const auto hex = make_lattice<2>(LatticeType::close_packed, Vec<2>(0, 0), Vec<2>(1.0, 0.7), 0.09);
  EXPECT_EQ(hex.geometry.rows[0] % 2, 0u);
  EXPECT_EQ(hex.geometry.rows[1] % 2, 0u);
  const double nn_h = hex.geometry.nearest_neighbour_distance();
  const auto sh = pair_stats(hex, nn_h);
  EXPECT_TRUE(close_rel(sh.min_across_face, sh.min_any, 1e-12, "hex across face"));
  EXPECT_TRUE(close_rel(sh.min_any, nn_h, 1e-12, "hex any"));
  EXPECT_EQ(sh.min_coordination, sh.max_coordination);

  const auto fcc =
      make_lattice<3>(LatticeType::close_packed, Vec<3>(0, 0, 0), Vec<3>(0.5, 0.6, 0.4), 0.1);
  const double nn_f = fcc.geometry.nearest_neighbour_distance();
  const auto sf = pair_stats(fcc, nn_f);
  EXPECT_TRUE(close_rel(sf.min_across_face, nn_f, 1e-12, "fcc across face"));
  EXPECT_TRUE(close_rel(sf.min_any, nn_f, 1e-12, "fcc any"));
  EXPECT_EQ(sf.min_coordination, sf.max_coordination);
}

TEST(Lattice, CellVolumeIsBoxVolumeOverCount) {
  const auto lat =
      make_lattice<3>(LatticeType::close_packed, Vec<3>(-1, 0, 0), Vec<3>(1, 0.3, 0.45), 0.07);
  const auto& g = lat.geometry;
  EXPECT_EQ(g.count, lat.positions.size());
  EXPECT_EQ(g.count, g.rows[0] * g.rows[1] * g.rows[2] / 2);
  EXPECT_TRUE(close_rel(g.cell_volume * double(g.count), 2 * 0.3 * 0.45, 1e-13, "volume"));
  for (const auto& x : lat.positions) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(x[k], g.lo[k]);
      EXPECT_LT(x[k], g.hi[k]);
    }
  }
}

TEST(Lattice, RejectsBadArguments) {
  EXPECT_THROW(make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 1), 0.0),
               std::invalid_argument);
  EXPECT_THROW(make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(0, 1), 0.1),
               std::invalid_argument);
  EXPECT_THROW(
      make_lattice_with_rows<2>(LatticeType::close_packed, Vec<2>(0, 0), Vec<2>(1, 1), {3, 4}),
      std::invalid_argument);
  EXPECT_THROW(parse_lattice("hexagonal"), std::invalid_argument);
  EXPECT_EQ(parse_lattice("close_packed"), LatticeType::close_packed);
  EXPECT_EQ(to_string(LatticeType::cubic), "cubic");
}

}  // namespace
}  // namespace shockbench::solver
