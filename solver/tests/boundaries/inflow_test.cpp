#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/inflow.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

template <int Dim>
ParticleSet<Dim> fluid_on(const Lattice<Dim>& lattice, const InflowSpec<Dim>& spec) {
  ParticleSet<Dim> p;
  p.resize(lattice.positions.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = lattice.positions[i];
    p.v[i] = Vec<Dim>::Zero();
    p.v[i][spec.axis] = (spec.side == 0 ? 1.0 : -1.0) * spec.state.speed;
    p.m[i] = spec.state.rho * lattice.geometry.cell_volume;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

// A driver's drift of the real particles: x += v dt, accumulated as a driver would.
template <int Dim>
void drift(ParticleSet<Dim>& p, std::size_t n_real, double dt) {
  for (std::size_t i = 0; i < n_real; ++i) p.x[i] += dt * p.v[i];
}

// The oracle: every particle given (reals and buffer) sits on the lattice of `g` shifted by
// V t along the flow, to 1e-12; no two share a lattice site; and the sites fill every grid
// index from the most upstream one to the last row of the original lattice, with the parity
// rule of close-packed lattices. Returns the number of sites checked.
template <int Dim>
std::size_t expect_perfect_lattice(const ParticleSet<Dim>& p, const LatticeGeometry<Dim>& g,
                                   int axis, double shift) {
  std::set<std::array<std::int64_t, Dim>> sites;
  double worst = 0.0;
  std::int64_t lowest = 0, highest = 0;
  bool first = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::array<std::int64_t, Dim> index{};
    for (int k = 0; k < Dim; ++k) {
      const double origin = g.lo[k] + 0.5 * g.row_spacing[k] + (k == axis ? shift : 0.0);
      const double s = (p.x[i][k] - origin) / g.row_spacing[k];
      index[k] = std::llround(s);
      worst = std::max(worst, std::abs(p.x[i][k] - origin - index[k] * g.row_spacing[k]));
    }
    EXPECT_TRUE(sites.insert(index).second) << "two particles on one lattice site, id " << p.id[i];
    if (uses_parity(g.type, Dim)) {
      std::int64_t sum = 0;
      for (int k = 0; k < Dim; ++k) sum += index[k];
      EXPECT_EQ(((sum % 2) + 2) % 2, 0) << "particle off the close-packed sublattice";
    }
    lowest = first ? index[axis] : std::min(lowest, index[axis]);
    highest = first ? index[axis] : std::max(highest, index[axis]);
    first = false;
  }
  EXPECT_TRUE(close_abs(worst, 0.0, 1e-12, "largest distance from a lattice site"));
  // No gaps: the count per grid row equals the lattice's count for that row.
  std::map<std::int64_t, std::size_t> per_row;
  for (const auto& s : sites) ++per_row[s[axis]];
  std::size_t transverse = 1;
  for (int k = 0; k < Dim; ++k) {
    if (k != axis) transverse *= g.rows[k];
  }
  for (std::int64_t row = lowest; row <= highest; ++row) {
    std::size_t expected = transverse;
    if (uses_parity(g.type, Dim)) {
      // Transverse points (one axis in 2D) with index parity matching the row: half, rounded.
      expected = (((row % 2) + 2) % 2 == 0) ? (transverse + 1) / 2 : transverse / 2;
    }
    EXPECT_EQ(per_row[row], expected) << "grid row " << row;
  }
  return sites.size();
}

InflowSpec<2> wind_tunnel_inlet(const Lattice<2>& lattice) {
  InflowSpec<2> spec;
  spec.lattice = lattice.geometry;
  spec.state = InflowState{1.4, 1.0 / (0.4 * 1.4), 1.0, 1.0, 2.0, 1.0};
  const double h = spec.eta * lattice.geometry.mean_spacing();
  spec.depth = 2.0 * h * 1.3;
  spec.first_id = static_cast<std::int64_t>(lattice.positions.size());
  return spec;
}

// Many steps, refill every step: the fluid that came in and the buffer form one perfect
// lattice, the joined count is exactly V t / d rows, and the mass flux is rho V t W.
TEST(InflowBuffer, LongRunKeepsOnePerfectLatticeAndExactCounts) {
  const auto lattice = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 0.5), 1.0 / 16);
  const auto spec = wind_tunnel_inlet(lattice);
  InflowBuffer<2> buffer(spec);
  auto p = fluid_on(lattice, spec);
  std::size_t n_real = p.size();
  buffer.refill(p, n_real);
  buffer.append(p);
  const double d = lattice.geometry.row_spacing[0];
  const double dt = 1.0 / 128;  // V dt = d / 4 exactly
  std::size_t joined = 0;
  double joined_mass = 0.0, joined_momentum = 0.0;
  double t = 0.0;
  for (int step = 1; step <= 400; ++step) {
    drift(p, n_real, dt);
    t += dt;
    const auto flux = buffer.advance(p, n_real, dt);
    n_real += flux.particles;
    joined += flux.particles;
    joined_mass += flux.totals.mass;
    joined_momentum += flux.totals.momentum[0];
    ASSERT_EQ(p.size(), n_real + buffer.size());
    if (step % 4 == 0) {
      // V t = (step / 4) d: exactly that many rows of 8 particles have joined.
      ASSERT_EQ(joined, static_cast<std::size_t>(step / 4) * 8) << "step " << step;
    }
    // The buffer always covers the slab of thickness depth upstream of the face.
    double upstream = 0.0;
    for (std::size_t i = n_real; i < p.size(); ++i) {
      ASSERT_LT(p.x[i][0], 0.0) << "buffer particle at or past the face";
      upstream = std::min(upstream, p.x[i][0]);
    }
    ASSERT_LE(upstream, -spec.depth + 0.5 * d);
  }
  EXPECT_TRUE(close_abs(buffer.time(), t, 0.0, "buffer clock"));
  // u t (rows per unit length) (particles per row).
  EXPECT_EQ(joined, static_cast<std::size_t>(std::llround(2.0 * t / d)) * 8);
  EXPECT_EQ(joined, 800u);
  const double width = 0.5;
  EXPECT_TRUE(close_rel(joined_mass, 1.4 * 2.0 * t * width, 1e-13, "inflow mass = rho V t W"));
  EXPECT_TRUE(close_rel(joined_momentum, 2.0 * joined_mass, 1e-13, "inflow momentum = V M"));
  const std::size_t sites = expect_perfect_lattice(p, lattice.geometry, 0, 2.0 * t);
  EXPECT_EQ(sites, p.size());
  // Fresh, unique ids, counting up from first_id in joining order.
  std::set<std::int64_t> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(ids.size(), p.size());
  for (std::size_t i = lattice.positions.size(); i < n_real; ++i) {
    ASSERT_EQ(p.id[i], spec.first_id + static_cast<std::int64_t>(i - lattice.positions.size()));
  }
  EXPECT_EQ(buffer.next_id(), spec.first_id + 800);
}

// A driver with a Verlet skin refills only at rebuilds and moves the block in between: the
// lattice stays perfect, and a row joins at the first refill after it crossed the face.
TEST(InflowBuffer, RefillAtRebuildsOnlyWithUpdatesBetween) {
  const auto lattice =
      make_lattice<2>(LatticeType::cubic, Vec<2>(0, -0.25), Vec<2>(0.5, 0.25), 1.0 / 20);
  auto spec = wind_tunnel_inlet(lattice);
  spec.state.speed = 3.0;
  spec.depth = 2.0 * spec.eta * lattice.geometry.mean_spacing() + 0.05;
  InflowBuffer<2> buffer(spec);
  auto p = fluid_on(lattice, spec);
  std::size_t n_real = p.size();
  buffer.refill(p, n_real);
  buffer.append(p);
  const double dt = 0.0023;  // not commensurate with the spacing
  std::size_t joined = 0;
  for (int step = 1; step <= 300; ++step) {
    drift(p, n_real, dt);
    buffer.advance(dt);
    if (step % 5 == 0) {
      const auto flux = buffer.refill(p, n_real);
      n_real += flux.particles;
      joined += flux.particles;
      buffer.append(p);
    } else {
      buffer.update(p);
    }
    ASSERT_EQ(p.size(), n_real + buffer.size());
  }
  expect_perfect_lattice(p, lattice.geometry, 0, 3.0 * buffer.time());
  // Rows joined: those with (n + 1/2) d <= V t at the last refill (step 300 is one).
  const double d = lattice.geometry.row_spacing[0];
  const auto rows = static_cast<std::size_t>(std::floor(3.0 * buffer.time() / d - 0.5)) + 1;
  EXPECT_EQ(joined, rows * lattice.geometry.rows[1]);
  EXPECT_EQ(buffer.rows_joined(), static_cast<std::int64_t>(rows));
}

// The buffer particles carry the inflow state and act as fixed neighbours.
TEST(InflowBuffer, BufferParticlesCarryTheInflowState) {
  const auto lattice = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 1), 0.1);
  auto spec = wind_tunnel_inlet(lattice);
  spec.level = 2;
  InflowBuffer<2> buffer(spec);
  auto p = fluid_on(lattice, spec);
  buffer.refill(p, p.size());
  buffer.append(p);
  ASSERT_GT(buffer.size(), 0u);
  const std::size_t n = lattice.positions.size();
  ASSERT_EQ(p.size(), n + buffer.size());
  for (std::size_t i = n; i < p.size(); ++i) {
    EXPECT_EQ(p.rho[i], 1.4);
    EXPECT_EQ(p.p[i], 1.0);
    EXPECT_EQ(p.u[i], spec.state.u);
    EXPECT_EQ(p.cs[i], 1.0);
    EXPECT_EQ(p.v[i][0], 2.0);
    EXPECT_EQ(p.v[i][1], 0.0);
    EXPECT_TRUE(close_rel(p.h[i], 1.2 * 0.1, 1e-15, "buffer h = eta Delta"));
    EXPECT_TRUE(close_rel(p.m[i], 1.4 * 0.01, 1e-15, "buffer m = rho Delta^2"));
    EXPECT_EQ(p.omega[i], 1.0);
    EXPECT_EQ(p.level[i], 2);
    EXPECT_GE(p.id[i], spec.first_id);
  }
  // Depth 2 h 1.3 = 0.312 with d = 0.1: rows at 0.05 .. 0.35 (the cell of 0.35 reaches 0.3).
  EXPECT_EQ(buffer.size(), 4u * 10u);
}

// Upper-face inflow (flow along -axis) on a close-packed lattice, and a 3D cubic case.
TEST(InflowBuffer, UpperFaceClosePackedLatticeStaysOnTheSublattice) {
  const auto lattice =
      make_lattice<2>(LatticeType::close_packed, Vec<2>(0, 0), Vec<2>(0.6, 0.8), 1.0 / 15);
  InflowSpec<2> spec;
  spec.lattice = lattice.geometry;
  spec.axis = 1;
  spec.side = 1;
  spec.state = InflowState{1.0, 1.0, 0.4, 0.75, 1.5, 1.0};
  spec.depth = 3.0 * spec.eta * lattice.geometry.mean_spacing();
  spec.first_id = 1000;
  InflowBuffer<2> buffer(spec);
  auto p = fluid_on(lattice, spec);
  std::size_t n_real = p.size();
  buffer.refill(p, n_real);
  buffer.append(p);
  double joined_mass = 0.0;
  for (int step = 0; step < 250; ++step) {
    drift(p, n_real, 0.003);
    const auto flux = buffer.advance(p, n_real, 0.003);
    n_real += flux.particles;
    joined_mass += flux.totals.mass;
    for (std::size_t i = n_real; i < p.size(); ++i) ASSERT_GT(p.x[i][1], 0.8);
  }
  expect_perfect_lattice(p, lattice.geometry, 1, -1.5 * buffer.time());
  // Mass flux rho V t W to within one row of particles (rows join whole).
  const double row_mass = 0.6 / lattice.geometry.row_spacing[0] / 2 * p.m[0];
  EXPECT_TRUE(close_abs(joined_mass, 1.0 * 1.5 * buffer.time() * 0.6, row_mass, "mass flux"));
  std::set<std::int64_t> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(ids.size(), p.size());
}

TEST(InflowBuffer, ThreeDimensionalLowerFace) {
  const auto lattice =
      make_lattice<3>(LatticeType::cubic, Vec<3>(0, 0, 0), Vec<3>(0.5, 0.25, 0.25), 1.0 / 8);
  InflowSpec<3> spec;
  spec.lattice = lattice.geometry;
  spec.axis = 0;
  spec.state = InflowState{2.0, 1.0, 0.8, 0.8, 1.0, 0.5};
  spec.depth = 2.0 * spec.eta / 8;
  InflowBuffer<3> buffer(spec);
  auto p = fluid_on(lattice, spec);
  std::size_t n_real = p.size();
  buffer.refill(p, n_real);
  buffer.append(p);
  for (int step = 0; step < 64; ++step) {
    drift(p, n_real, 1.0 / 64);
    n_real += buffer.advance(p, n_real, 1.0 / 64).particles;
  }
  // V t = 1 = 8 rows of 2 x 2 particles.
  EXPECT_EQ(n_real, lattice.positions.size() + 8 * 4);
  expect_perfect_lattice(p, lattice.geometry, 0, 1.0);
}

TEST(InflowBuffer, RejectsBadParameters) {
  const auto lattice = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 1), 0.1);
  const auto good = wind_tunnel_inlet(lattice);
  EXPECT_NO_THROW(InflowBuffer<2>{good});
  auto bad = good;
  bad.state.speed = 0.9;  // subsonic
  EXPECT_THROW(InflowBuffer<2>{bad}, std::invalid_argument);
  bad = good;
  bad.depth = 1.9 * good.eta * 0.1;  // < support h
  EXPECT_THROW(InflowBuffer<2>{bad}, std::invalid_argument);
  bad = good;
  bad.axis = 2;
  EXPECT_THROW(InflowBuffer<2>{bad}, std::invalid_argument);
  bad = good;
  bad.state.rho = 0.0;
  EXPECT_THROW(InflowBuffer<2>{bad}, std::invalid_argument);
  bad = good;
  bad.lattice = LatticeGeometry<2>{};
  EXPECT_THROW(InflowBuffer<2>{bad}, std::invalid_argument);
  InflowBuffer<2> buffer(good);
  EXPECT_THROW(buffer.advance(-1e-3), std::invalid_argument);
  ParticleSet<2> p;
  EXPECT_THROW(buffer.refill(p, 1), std::invalid_argument);
  EXPECT_THROW(buffer.update(p), std::logic_error);
}

}  // namespace
}  // namespace shockbench::solver
