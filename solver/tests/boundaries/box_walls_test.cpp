#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/solver/kernels/kernel.hpp>
#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

template <int Dim>
ParticleSet<Dim> particles_at(const std::vector<Vec<Dim>>& positions, double m, double h) {
  ParticleSet<Dim> set;
  set.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    set.x[i] = positions[i];
    set.m[i] = m;
    set.h[i] = h;
    set.id[i] = static_cast<std::int64_t>(i);
  }
  return set;
}

// Deterministic scattered points in [lo, hi] (a Kronecker sequence), so particles sit at all
// distances from the faces, not only on lattice rows.
template <int Dim>
std::vector<Vec<Dim>> scattered(std::size_t n, const Vec<Dim>& lo, const Vec<Dim>& hi) {
  const double alpha[3] = {0.7548776662466927, 0.5698402909980532, 0.4301597090019468};
  std::vector<Vec<Dim>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) {
      const double f = std::fmod(0.5 + alpha[k] * double(i + 1), 1.0);
      x[i][k] = lo[k] + f * (hi[k] - lo[k]);
    }
  }
  return x;
}

// The oracle: ghost (parent, pattern) pairs a fluid particle needs, from the definition. Pattern
// digits per axis: none, lower, upper; a reflection is needed where the face is a wall and the
// particle is closer to it than reach.
template <int Dim>
std::set<std::pair<std::size_t, int>> expected_ghosts(const ParticleSet<Dim>& p, std::size_t n,
                                                      const BoxFaces<Dim>& spec, double reach) {
  std::set<std::pair<std::size_t, int>> out;
  int combos = 1;
  for (int k = 0; k < Dim; ++k) combos *= 3;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 1; c < combos; ++c) {
      int rest = c;
      int pattern = 0;
      bool needed = true;
      for (int k = 0; k < Dim; ++k) {
        const int digit = rest % 3;
        rest /= 3;
        if (digit == 0) continue;
        const int side = digit - 1;
        const double d = side == 0 ? p.x[i][k] - spec.box.lo[k] : spec.box.hi[k] - p.x[i][k];
        needed = needed && spec.is_wall(k, side) && d < reach;
        pattern |= reflect_bit(k, side);
      }
      if (needed) out.insert({i, pattern});
    }
  }
  return out;
}

// Summation density rho_i = sum_j m_j W(|x_i - x_j|, h_i) over reals and ghosts, brute force.
template <int Dim>
std::vector<double> summation_density(const ParticleSet<Dim>& p, const Box<Dim>& box,
                                      std::size_t n_real) {
  using K = Kernel<CubicSpline, Dim>;
  const NeighbourList list = brute_force_neighbours(p, box, K::support);
  std::vector<double> rho(n_real);
  for (std::size_t i = 0; i < n_real; ++i) {
    rho[i] = p.m[i] * K::W(0.0, p.h[i]);
    for (const auto j : list.of(i)) {
      rho[i] += p.m[j] * K::W(box.separation(p.x[i], p.x[j]).norm(), p.h[i]);
    }
  }
  return rho;
}

TEST(WallGhosts, EveryParticleWithinReachHasItsMirrorsAndNoneBeyond) {
  // Axis 0: walls both sides; axis 1: wall below, open above.
  BoxFaces<2> spec =
      BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 0.6), {FaceKind::wall, FaceKind::wall});
  spec.faces[1][1] = FaceKind::open;
  const double reach = 0.15;
  auto p = particles_at<2>(scattered<2>(400, spec.box.lo, spec.box.hi), 1.0, 0.05);
  WallGhosts<2> ghosts;
  const std::size_t n = ghosts.make(p, 400, spec, reach);
  ASSERT_EQ(p.size(), 400 + n);
  std::set<std::pair<std::size_t, int>> made;
  for (std::size_t g = 0; g < n; ++g) made.insert({ghosts.parents()[g], ghosts.patterns()[g]});
  EXPECT_EQ(made.size(), n) << "duplicate ghosts";
  const auto expected = expected_ghosts(p, 400, spec, reach);
  EXPECT_EQ(made, expected);
  EXPECT_GT(n, 100u);
  for (std::size_t g = 0; g < n; ++g) {
    EXPECT_EQ(ghosts.patterns()[g] & reflect_bit(1, 1), 0) << "ghost across an open face";
  }
}

TEST(WallGhosts, CornerGetsDoubleAndTripleMirrors) {
  const auto spec = BoxFaces<3>::with_axes(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1),
                                           {FaceKind::wall, FaceKind::wall, FaceKind::wall});
  auto p = particles_at<3>({Vec<3>(0.1, 0.2, 0.05), Vec<3>(0.1, 0.5, 0.5), Vec<3>(0.5, 0.5, 0.5),
                            Vec<3>(0.9, 0.95, 0.5)},
                           1.0, 0.1);
  WallGhosts<3> ghosts;
  ASSERT_EQ(ghosts.make(p, 4, spec, 0.3), 7u + 1u + 0u + 3u);
  const std::set<std::vector<double>> corner_images = [&] {
    std::set<std::vector<double>> s;
    for (std::size_t g = 0; g < ghosts.size(); ++g) {
      if (ghosts.parents()[g] == 0) {
        const auto& x = p.x[4 + g];
        s.insert({x[0], x[1], x[2]});
      }
    }
    return s;
  }();
  const std::set<std::vector<double>> expected = {
      {-0.1, 0.2, 0.05},  {0.1, -0.2, 0.05},  {0.1, 0.2, -0.05},  {-0.1, -0.2, 0.05},
      {-0.1, 0.2, -0.05}, {0.1, -0.2, -0.05}, {-0.1, -0.2, -0.05}};
  EXPECT_EQ(corner_images, expected);
  // The edge particle near the two upper faces: images at (1.1, 0.95), (0.9, 1.05), (1.1, 1.05).
  std::vector<Vec<3>> edge;
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    if (ghosts.parents()[g] == 3) edge.push_back(p.x[4 + g]);
  }
  ASSERT_EQ(edge.size(), 3u);
  EXPECT_TRUE(close_abs(edge[2][0], 1.1, 1e-15, "double mirror x"));
  EXPECT_TRUE(close_abs(edge[2][1], 1.05, 1e-15, "double mirror y"));
}

TEST(WallGhosts, UpdateMirrorsFieldsFromParents) {
  const auto spec =
      BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 1), {FaceKind::wall, FaceKind::periodic});
  auto p = particles_at<2>({Vec<2>(0.05, 0.5), Vec<2>(0.5, 0.5), Vec<2>(0.97, 0.02)}, 2.0, 0.05);
  WallGhosts<2> ghosts;
  ASSERT_EQ(ghosts.make(p, 3, spec, 0.1), 2u);  // y is periodic: no ghosts there
  // The parents' state changes after make() (as after a density loop and a drift).
  for (std::size_t i = 0; i < 3; ++i) {
    const double s = double(i + 1);
    p.x[i] += Vec<2>(0.001 * s, 0.002);
    p.v[i] = Vec<2>(1.5 * s, -0.5 * s);
    p.a[i] = Vec<2>(-3.0 * s, 7.0 * s);
    p.rho[i] = 1.1 * s;
    p.p[i] = 0.7 * s;
    p.u[i] = 2.3 * s;
    p.cs[i] = 1.9 * s;
    p.h[i] = 0.04 * s;
    p.alpha[i] = 0.3 * s;
    p.omega[i] = 0.95 * s;
    p.dudt[i] = -0.2 * s;
    p.div_v[i] = 0.6 * s;
    p.level[i] = static_cast<std::uint8_t>(i);
  }
  ghosts.update(p, 3);
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    const std::size_t i = 3 + g;
    const std::size_t j = ghosts.parents()[g];
    const double face = j == 0 ? 0.0 : 1.0;
    EXPECT_TRUE(close_abs(p.x[i][0], 2 * face - p.x[j][0], 1e-15, "mirrored x"));
    EXPECT_EQ(p.x[i][1], p.x[j][1]);
    EXPECT_EQ(p.v[i][0], -p.v[j][0]);
    EXPECT_EQ(p.v[i][1], p.v[j][1]);
    EXPECT_EQ(p.a[i][0], -p.a[j][0]);
    EXPECT_EQ(p.a[i][1], p.a[j][1]);
    EXPECT_EQ(p.m[i], p.m[j]);
    EXPECT_EQ(p.rho[i], p.rho[j]);
    EXPECT_EQ(p.p[i], p.p[j]);
    EXPECT_EQ(p.u[i], p.u[j]);
    EXPECT_EQ(p.cs[i], p.cs[j]);
    EXPECT_EQ(p.h[i], p.h[j]);
    EXPECT_EQ(p.alpha[i], p.alpha[j]);
    EXPECT_EQ(p.omega[i], p.omega[j]);
    EXPECT_EQ(p.dudt[i], p.dudt[j]);
    EXPECT_EQ(p.div_v[i], p.div_v[j]);
    EXPECT_EQ(p.level[i], p.level[j]);
    EXPECT_LT(p.id[i], 0);
  }
  EXPECT_NE(p.id[3], p.id[4]);
  EXPECT_EQ(p.id[3], wall_ghost_id(0, reflect_bit(0, 0)));
  EXPECT_THROW(ghosts.update(p, 2), std::logic_error);
}

TEST(WallGhosts, GhostsNeverLieInsideTheFluidAndMakeReplacesOldGhosts) {
  const auto spec = BoxFaces<3>::with_axes(Vec<3>(-1, 0, 0), Vec<3>(1, 0.5, 0.5),
                                           {FaceKind::wall, FaceKind::wall, FaceKind::open});
  auto p = particles_at<3>(scattered<3>(2000, spec.box.lo, spec.box.hi), 1.0, 0.05);
  WallGhosts<3> ghosts;
  const std::size_t first = ghosts.make(p, 2000, spec, 0.12);
  const std::size_t second = ghosts.make(p, 2000, spec, 0.12);
  EXPECT_EQ(first, second);
  ASSERT_EQ(p.size(), 2000 + second);
  for (std::size_t i = 2000; i < p.size(); ++i) {
    bool outside = false;
    for (int k = 0; k < 3; ++k) {
      outside = outside || p.x[i][k] < spec.box.lo[k] || p.x[i][k] > spec.box.hi[k];
    }
    EXPECT_TRUE(outside) << "ghost " << i << " inside the fluid";
  }
}

TEST(WallGhosts, RejectsBadReachAndParticlesOutsideWalls) {
  const auto spec =
      BoxFaces<1>::with_axes(Vec<1>(0.0), Vec<1>(1.0), std::array<FaceKind, 1>{FaceKind::wall});
  auto p = particles_at<1>({Vec<1>(0.5)}, 1.0, 0.1);
  WallGhosts<1> ghosts;
  EXPECT_THROW(ghosts.make(p, 1, spec, 0.0), std::invalid_argument);
  EXPECT_THROW(ghosts.make(p, 1, spec, 0.6), std::invalid_argument);  // > half the box
  p.x[0][0] = -0.01;
  EXPECT_THROW(ghosts.make(p, 1, spec, 0.2), std::invalid_argument);
}

// The point of ghosts: on a cubic lattice with the faces halfway between rows, the summation
// density of every particle, at walls, edges and corners too, equals the interior one (to
// round-off: the ghosts continue the lattice exactly).
template <int Dim>
void expect_uniform_density_with_ghosts(const std::array<FaceKind, Dim>& kinds, double resolution) {
  using K = Kernel<CubicSpline, Dim>;
  const Vec<Dim> lo = Vec<Dim>::Zero();
  const Vec<Dim> hi = Vec<Dim>::Ones();
  const auto spec = BoxFaces<Dim>::with_axes(lo, hi, kinds);
  const auto lat = make_lattice<Dim>(LatticeType::cubic, lo, hi, 1.0 / resolution);
  const double h = CubicSpline::default_eta * lat.geometry.mean_spacing();
  auto p = particles_at<Dim>(lat.positions, lat.geometry.cell_volume, h);
  const std::size_t n = p.size();
  WallGhosts<Dim> ghosts;
  ghosts.make(p, n, spec, K::support * h);
  const auto rho = summation_density(p, spec.box, n);
  // Reference: an interior particle of the same lattice in a fully periodic box.
  Box<Dim> periodic = spec.box;
  periodic.periodic.fill(true);
  ParticleSet<Dim> reals = particles_at<Dim>(lat.positions, lat.geometry.cell_volume, h);
  const double rho_interior = summation_density(reals, periodic, n)[0];
  const auto [min_it, max_it] = std::minmax_element(rho.begin(), rho.end());
  EXPECT_TRUE(close_rel(*min_it, rho_interior, 1e-12, "lowest density with ghosts"));
  EXPECT_TRUE(close_rel(*max_it, rho_interior, 1e-12, "highest density with ghosts"));
  // Without the ghosts, the corner particle (index 0) misses most of its neighbours.
  reals.x = lat.positions;
  const double rho_corner_bare = summation_density(reals, spec.box, n)[0];
  EXPECT_LT(rho_corner_bare, 0.8 * rho_interior);
}

TEST(WallGhosts, SummationDensityAtWallsEqualsInteriorOnCubicLattice2D) {
  expect_uniform_density_with_ghosts<2>({FaceKind::wall, FaceKind::wall}, 20);
}
TEST(WallGhosts, SummationDensityAtWallsEqualsInteriorOnCubicLattice3D) {
  expect_uniform_density_with_ghosts<3>({FaceKind::wall, FaceKind::wall, FaceKind::wall}, 8);
}
TEST(WallGhosts, SummationDensityWithWallsAndPeriodicAxisIsUniform) {
  expect_uniform_density_with_ghosts<2>({FaceKind::wall, FaceKind::periodic}, 16);
}

// Close-packed (hexagonal) lattices are not mirror-symmetric about a plane between rows, so their
// ghosts only approximate the lattice's continuation. Bounds (engineering, not exact): a wall
// normal to axis 1 lies between hexagonal rows, and the density error stays below 0.5%; a wall
// normal to axis 0 cuts the rows, mirror images come within a/2 of their parents, and the error
// stays below 5% (about 2-3% at 16-32 particles per unit length, h = 1.2 Delta).
void expect_hex_density_error_below(int wall_axis, double bound) {
  std::array<FaceKind, 2> kinds{FaceKind::periodic, FaceKind::periodic};
  kinds[wall_axis] = FaceKind::wall;
  const auto spec = BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(1, 1), kinds);
  const auto lat = make_lattice<2>(LatticeType::close_packed, spec.box.lo, spec.box.hi, 1.0 / 24);
  const double h = CubicSpline::default_eta * lat.geometry.mean_spacing();
  auto p = particles_at<2>(lat.positions, lat.geometry.cell_volume, h);
  const std::size_t n = p.size();
  WallGhosts<2> ghosts;
  ghosts.make(p, n, spec, CubicSpline::support * h);
  const auto rho = summation_density(p, spec.box, n);
  Box<2> periodic = spec.box;
  periodic.periodic.fill(true);
  const auto reals = particles_at<2>(lat.positions, lat.geometry.cell_volume, h);
  const double rho_interior = summation_density(reals, periodic, n)[0];
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(close_rel(rho[i], rho_interior, bound, "hex density at a wall"))
        << "particle " << i;
  }
}

TEST(WallGhosts, HexagonalLatticeDensityAtWallBetweenRows) {
  expect_hex_density_error_below(1, 5e-3);
}
TEST(WallGhosts, HexagonalLatticeDensityAtWallAcrossRows) {
  expect_hex_density_error_below(0, 5e-2);
}

}  // namespace
}  // namespace shockbench::solver
