// The domain decomposition over real MPI ranks (run by ctest through mpiexec with 1 to 4 ranks):
// every particle owned once, a halo holding every neighbour a brute-force search over the whole
// set finds, fields refreshed from the owners, and passes that never write the halo.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>
#include <shockbench/solver/parallel/domain_decomposition.hpp>

namespace shockbench::solver {
namespace {

const Communicator& world() {
  return Communicator::world();
}

// The same random set on every rank: positions in the box, h in [h_lo, h_hi], id = index.
template <int Dim>
ParticleSet<Dim> random_set(std::size_t n, const Box<Dim>& box, double h_lo, double h_hi,
                            unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParticleSet<Dim> p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) p.x[i][k] = box.lo[k] + unit(rng) * (box.hi[k] - box.lo[k]);
    for (int k = 0; k < Dim; ++k) p.v[i][k] = unit(rng) - 0.5;
    p.h[i] = h_lo + unit(rng) * (h_hi - h_lo);
    p.m[i] = 1.0 / double(n);
    p.rho[i] = 1.0;
    p.u[i] = 1.0 + unit(rng);
    p.p[i] = 0.4 * p.rho[i] * p.u[i];
    p.cs[i] = std::sqrt(1.4 * p.p[i] / p.rho[i]);
    p.alpha[i] = 1.0;
    p.id[i] = std::int64_t(i);
  }
  return p;
}

// Moves every particle by up to `step` (the same on every rank), wrapping periodic axes.
template <int Dim>
void jiggle(ParticleSet<Dim>& p, const Box<Dim>& box, double step, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec<Dim>> moves(p.size());
  for (auto& m : moves)
    for (int k = 0; k < Dim; ++k) m[k] = step * unit(rng);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += moves[std::size_t(p.id[i])];
    for (int k = 0; k < Dim; ++k) {
      const double L = box.hi[k] - box.lo[k];
      if (box.periodic[k]) p.x[i][k] -= L * std::floor((p.x[i][k] - box.lo[k]) / L);
      p.x[i][k] = std::clamp(p.x[i][k], box.lo[k], std::nextafter(box.hi[k], box.lo[k]));
    }
  }
}

template <int Dim>
void check_halo_against_brute_force(const Box<Dim>& box, std::size_t n) {
  const double factor = 2.0 * 1.15;  // cubic spline support with the default skin
  ParticleSet<Dim> all = random_set<Dim>(n, box, 0.02, 0.07, 7);
  ParticleSet<Dim> mine = all;
  DomainDecomposition<Dim> d(world(), box, 0.05);
  d.keep_own_share(mine);
  std::size_t owned = mine.size();
  // Every particle owned by exactly one rank.
  EXPECT_EQ(world().sum(std::int64_t(owned)), std::int64_t(n));
  // Particles cross domain boundaries and periodic faces, then go to their new owners.
  jiggle(all, box, 0.15, 11);
  for (std::size_t i = 0; i < owned; ++i) mine.x[i] = all.x[std::size_t(mine.id[i])];
  std::vector<Vec<Dim>> carried_v(owned);
  for (std::size_t i = 0; i < owned; ++i) carried_v[i] = Vec<Dim>::Constant(double(mine.id[i]));
  d.migrate(mine, owned, CarriedColumns<Dim>{{&carried_v}, {}});
  EXPECT_EQ(world().sum(std::int64_t(owned)), std::int64_t(n));
  for (std::size_t i = 0; i < owned; ++i) {
    EXPECT_EQ(d.owner(mine.x[i]), world().rank()) << "id " << mine.id[i];
    EXPECT_EQ(carried_v[i][0], double(mine.id[i])) << "a carried column lost its particle";
  }
  // The oracle: every pair within factor * max(h_i, h_j), minimum image, over the whole set.
  auto check_halo = [&](const char* when) {
    d.make_halo(mine, owned, factor);
    ASSERT_EQ(mine.size(), owned + d.halo_size());
    std::set<std::int64_t> here;
    for (std::size_t i = 0; i < mine.size(); ++i)
      EXPECT_TRUE(here.insert(mine.id[i]).second) << "id " << mine.id[i] << " twice";
    std::size_t missing = 0, pairs = 0;
    for (std::size_t i = 0; i < owned; ++i) {
      const std::size_t gi = std::size_t(mine.id[i]);
      for (std::size_t j = 0; j < n; ++j) {
        const double r = factor * std::max(all.h[gi], all.h[j]);
        if (box.separation(all.x[gi], all.x[j]).squaredNorm() < r * r) {
          ++pairs;
          if (here.count(std::int64_t(j)) == 0) ++missing;
        }
      }
    }
    EXPECT_EQ(missing, 0u) << "of " << pairs << " pairs on rank " << world().rank() << " " << when;
  };
  check_halo("after the migration");
  // A density retry makes the halo again without a migration: particles are then not all in
  // their owner's key range.
  jiggle(all, box, 0.1, 13);
  for (std::size_t i = 0; i < owned; ++i) mine.x[i] = all.x[std::size_t(mine.id[i])];
  check_halo("after the particles moved on");
  // The halo's fields come from the owners.
  for (std::size_t i = 0; i < owned; ++i) mine.rho[i] = 2.0 * double(mine.id[i]) + 1.0;
  d.refresh_halo(mine, owned, HaloFields::all);
  for (std::size_t i = owned; i < mine.size(); ++i)
    EXPECT_EQ(mine.rho[i], 2.0 * double(mine.id[i]) + 1.0) << "halo id " << mine.id[i];
  // A partial refresh sends its fields and leaves the others as they were.
  for (std::size_t i = 0; i < owned; ++i) {
    mine.rho[i] = 3.0 * double(mine.id[i]);
    mine.u[i] = 5.0 * double(mine.id[i]);
  }
  d.refresh_halo(mine, owned, HaloFields::evaluated);
  for (std::size_t i = owned; i < mine.size(); ++i) {
    EXPECT_EQ(mine.rho[i], 3.0 * double(mine.id[i])) << "halo id " << mine.id[i];
    EXPECT_NE(mine.u[i], 5.0 * double(mine.id[i])) << "halo id " << mine.id[i];
  }
  d.refresh_halo(mine, owned, HaloFields::moved);
  for (std::size_t i = owned; i < mine.size(); ++i)
    EXPECT_EQ(mine.u[i], 5.0 * double(mine.id[i])) << "halo id " << mine.id[i];
  // Gathered on rank 0: every particle once, in id order, with its owner's values.
  const ParticleSet<Dim> back = d.gather(mine, owned);
  if (world().root()) {
    ASSERT_EQ(back.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(back.id[i], std::int64_t(i));
      EXPECT_EQ(back.x[i], all.x[i]);
    }
  } else {
    EXPECT_EQ(back.size(), 0u);
  }
}

TEST(DomainDecomposition, HaloHoldsEveryNeighbourInAPeriodicSquare) {
  Box<2> box;
  box.periodic = {true, true};
  check_halo_against_brute_force<2>(box, 1500);
}

TEST(DomainDecomposition, HaloHoldsEveryNeighbourInAWalledCube) {
  Box<3> box;
  box.lo = Vec<3>(-0.5, -0.5, -0.5);
  box.hi = Vec<3>(0.5, 0.5, 0.5);
  check_halo_against_brute_force<3>(box, 1200);
}

TEST(DomainDecomposition, AThinSlabWithMoreRanksThanParticlesLeavesDomainsEmpty) {
  Box<1> box;
  const std::size_t n = 3;  // fewer than 4 ranks: some own nothing
  ParticleSet<1> mine = random_set<1>(n, box, 0.2, 0.3, 3);
  DomainDecomposition<1> d(world(), box);
  d.keep_own_share(mine);
  std::size_t owned = mine.size();
  EXPECT_EQ(world().sum(std::int64_t(owned)), std::int64_t(n));
  d.migrate(mine, owned, {});
  d.make_halo(mine, owned, 2.3);
  EXPECT_EQ(world().sum(std::int64_t(owned)), std::int64_t(n));
  // Every particle is a neighbour of every other here; an empty domain needs no halo.
  EXPECT_EQ(owned + d.halo_size(), owned > 0 ? n : 0u);
}

// The density and force passes write particles [0, n_active) only: the halo after them is
// bit for bit what the owners sent.
TEST(DomainDecomposition, DensityAndForcePassesNeverWriteTheHalo) {
  Box<2> box;
  box.periodic = {true, true};
  ParticleSet<2> p = random_set<2>(900, box, 0.05, 0.06, 5);
  DomainDecomposition<2> d(world(), box);
  d.keep_own_share(p);
  std::size_t owned = p.size();
  d.migrate(p, owned, {});
  d.make_halo(p, owned, 2.0 * 1.15);
  const ParticleSet<2> before = p;
  CellList<2> cells(2.0, 0.15);
  cells.build(p, box);
  NeighbourList list;
  cells.neighbours(list);
  Scheme scheme;
  DensityWorkspace<2> dw;
  compute_density(p, owned, list, {}, box, scheme, dw);
  ForceWorkspace<2> fw;
  compute_forces(p, owned, list, box, scheme, fw);
  std::size_t written = 0;
  for (std::size_t i = owned; i < p.size(); ++i) {
    written += p.rho[i] != before.rho[i] || p.h[i] != before.h[i] || p.a[i] != before.a[i]
               || p.dudt[i] != before.dudt[i] || p.omega[i] != before.omega[i]
               || p.div_v[i] != before.div_v[i];
  }
  EXPECT_EQ(written, 0u) << "halo particles written on rank " << world().rank();
  // And the owned ones were computed (the test could tell).
  std::size_t computed = 0;
  for (std::size_t i = 0; i < owned; ++i) computed += p.rho[i] != before.rho[i];
  EXPECT_EQ(computed, owned);
}

}  // namespace
}  // namespace shockbench::solver

namespace {

// The other ranks print only their failures, marked with the rank.
class FailurePrinter : public ::testing::EmptyTestEventListener {
  void OnTestPartResult(const ::testing::TestPartResult& r) override {
    if (r.failed())
      std::printf("[rank %d] %s:%d: %s\n", shockbench::solver::Communicator::world().rank(),
                  r.file_name() ? r.file_name() : "?", r.line_number(), r.summary());
  }
};

}  // namespace

int main(int argc, char** argv) {
  const shockbench::solver::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!shockbench::solver::Communicator::world().root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new FailurePrinter);
  }
  return RUN_ALL_TESTS();
}
