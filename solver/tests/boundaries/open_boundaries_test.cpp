// Every boundary block together, in the order of inflow.hpp, on the Mach 3 wind tunnel
// (docs/method.md sec. 4.1): inflow buffer on the left, outflow layer on the right, the floor with
// the step as one polygon wall, the top as a box-face wall. On a cubic lattice with every wall
// halfway between rows, each block continues the lattice, and where two meet (inflow and floor,
// inflow and top, outflow and top, outflow and step top, the step's corners) the images of
// images do too: the summation density of every real particle equals the interior one.

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "support/sph_sums.hpp"
#include "support/wall_bodies.hpp"
#include "support/worst_error.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/boundaries/box_walls.hpp>
#include <shockbench/solver/boundaries/inflow.hpp>
#include <shockbench/solver/boundaries/outflow.hpp>
#include <shockbench/solver/boundaries/polygon_walls.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_rel;

TEST(OpenBoundaries, WindTunnelStackGivesTheInteriorDensityEverywhere) {
  const double spacing = 1.0 / 20, rho = 1.4;
  const double h = CubicSpline::default_eta * spacing;
  const double reach = CubicSpline::support * h;
  const double margin = 3 * spacing;  // >= reach, whole rows
  const std::vector<Body> bodies{test::step_floor()};
  // Fluid: the lattice on [0, 3 + margin] x [0, 1] outside the step.
  const auto lattice =
      make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(3 + margin, 1), spacing);
  ParticleSet<2> p;
  for (const auto& x : lattice.positions) {
    if (inside(bodies[0], x)) continue;
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.v[i] = Vec<2>(3, 0);
    p.m[i] = rho * lattice.geometry.cell_volume;
    p.rho[i] = rho;
    p.h[i] = h;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  std::size_t n_real = p.size();

  InflowSpec<2> in;
  in.lattice = lattice.geometry;
  in.state = InflowState{};
  in.depth = reach;
  in.first_id = static_cast<std::int64_t>(n_real);
  InflowBuffer<2> buffer(in);
  OutflowBoundary<2> outflow(OutflowSpec<2>{0, 1, 3.0, margin, spacing});
  BoxFaces<2> box =
      BoxFaces<2>::with_axes(Vec<2>(0, 0), Vec<2>(3 + margin, 1), {FaceKind::open, FaceKind::open});
  box.faces[1][1] = FaceKind::wall;  // the top; the floor is the polygon wall
  PolygonWallGhosts walls;
  WallGhosts<2> top;

  // One rebuild, in the documented order.
  EXPECT_EQ(reflect_out_of_bodies(p, n_real, bodies), 0u);
  n_real -= outflow.remove(p, n_real).particles;
  n_real += buffer.refill(p, n_real).particles;
  buffer.append(p);
  outflow.make_ghosts(p, n_real, reach);
  walls.make(p, p.size(), bodies, reach);
  const std::size_t before_top = p.size();
  top.make(p, before_top, box, reach);
  ASSERT_EQ(p.size(), n_real + buffer.size() + outflow.size() + walls.size() + top.size());
  EXPECT_GT(buffer.size(), 0u);
  EXPECT_GT(outflow.size(), 0u);
  EXPECT_GT(walls.size(), 0u);
  EXPECT_GT(top.size(), 0u);
  // Images of images exist at the block junctions: polygon images of buffer particles and of
  // the outflow layer, top-wall images of both.
  std::size_t of_buffer = 0, of_outflow = 0;
  for (const std::size_t j : walls.parents()) {
    of_buffer += (j >= buffer.offset() && j < buffer.offset() + buffer.size()) ? 1 : 0;
    of_outflow += (j >= outflow.offset() && j < outflow.offset() + outflow.size()) ? 1 : 0;
  }
  EXPECT_GT(of_buffer, 0u);
  EXPECT_GT(of_outflow, 0u);
  // The ghost updates in block order leave everything where make() put it.
  const auto made = p.x;
  outflow.update(p);
  walls.update(p);
  top.update(p, before_top);
  EXPECT_EQ(p.x, made);

  Box<2> periodic{Vec<2>(0, 0), Vec<2>(1, 1), {true, true}};
  ParticleSet<2> cell;
  const auto unit = make_lattice<2>(LatticeType::cubic, Vec<2>(0, 0), Vec<2>(1, 1), spacing);
  cell.resize(unit.positions.size());
  for (std::size_t i = 0; i < cell.size(); ++i) {
    cell.x[i] = unit.positions[i];
    cell.m[i] = p.m[0];
    cell.h[i] = h;
  }
  const double rho_interior = test::summation_density(cell, periodic, 1)[0];
  const Box<2> open{Vec<2>(-1, -1), Vec<2>(5, 2), {false, false}};
  const auto density = test::summation_density(p, open, n_real);
  test::WorstRelativeError worst;
  for (std::size_t i = 0; i < n_real; ++i) worst.add(density[i], rho_interior, i);
  EXPECT_TRUE(close_rel(worst.value, worst.reference, 1e-12, "worst density, all reals"))
      << "at " << p.x[worst.index].transpose();
  // Ids: the reals' are unique and non-negative; ghosts' are negative except box-wall images of
  // ghosts (WallGhosts maps a negative parent id to a positive one), which are counted here.
  std::set<std::int64_t> real_ids(p.id.begin(), p.id.begin() + n_real);
  EXPECT_EQ(real_ids.size(), n_real);
  std::size_t positive_ghost_ids = 0;
  for (std::size_t i = n_real + buffer.size(); i < p.size(); ++i) {
    if (p.id[i] >= 0) {
      ++positive_ghost_ids;
      EXPECT_GE(i, before_top) << "only box-wall images of ghosts may have ids >= 0";
    }
  }
  RecordProperty("box_wall_images_of_ghosts_with_positive_ids", int(positive_ghost_ids));
}

}  // namespace
}  // namespace shockbench::solver
