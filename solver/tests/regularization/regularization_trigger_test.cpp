// The regularization triggers: lattice displacement (by id, through sorting), the
// partition-of-unity error against hand-computed cubic-spline lattice sums, and the decision.

#include <numeric>
#include <stdexcept>

#include "support/regularization_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/solver/regularization/regularization_trigger.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

TEST(RegularizationTrigger, DisplacementIsTrackedByIdThroughSorting) {
  const LevelHierarchy levels{.h0 = 1.5 / 8.0, .eta = 1.5, .max_level = 0};
  const auto domain = test::uniform_domain<2>(FaceKind::periodic);
  auto p = test::particles_on_nodes(make_level_nodes<2>(make_level_grid(domain.box, levels), {}),
                                    levels, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = 500 + static_cast<std::int64_t>(i);
  const auto record = record_lattice(p, p.size(), levels.eta);
  EXPECT_TRUE(close_abs(lattice_displacement(p, p.size(), record, domain.box).value, 0.0, 0.0,
                        "on the lattice"));
  // Particle 5 moves 0.3 spacings; particle 0 crosses the periodic face (0.1 spacings).
  const double d = levels.spacing(0);
  p.x[5][1] += 0.3 * d;
  p.x[0] = domain.box.wrap(p.x[0] - Vec<2>(0.1 * d, 0.0));
  std::vector<std::size_t> reversed(p.size());
  std::iota(reversed.rbegin(), reversed.rend(), std::size_t{0});
  p.permute(reversed);
  const auto m = lattice_displacement(p, p.size(), record, domain.box);
  EXPECT_TRUE(close_rel(m.value, 0.3, 1e-12, "largest displacement / spacing"));
  EXPECT_EQ(p.id[m.index], 505);
  EXPECT_EQ(m.measured, p.size());
  // A particle whose id is not in the record (inflow) is not measured.
  p.id[0] = 99;
  EXPECT_EQ(lattice_displacement(p, p.size(), record, domain.box).measured, p.size() - 1);
  // Ids must be consecutive to be recorded.
  EXPECT_THROW(record_lattice(p, p.size(), levels.eta), std::invalid_argument);
}

// On a 1D lattice of spacing Delta the cubic spline sums to one exactly for h = Delta and
// h = 2 Delta (sums of the B-spline values: with h = Delta, 2/3 (1 + 2 (1/4)) = 1; with h = 2
// Delta, (2/3)/2 (1 + 2 (23/32 + 1/4 + 1/32)) = 1). Doubling one particle's volume m/rho adds its
// term: V W(0) = (2/3) Delta / h at itself.
TEST(RegularizationTrigger, PartitionOfUnityErrorOnAOneDimensionalLattice) {
  for (const double eta : {1.0, 2.0}) {
    const LevelHierarchy levels{.h0 = eta / 16.0, .eta = eta, .max_level = 0};
    const auto domain = test::uniform_domain<1>(FaceKind::periodic);
    auto p = test::particles_on_nodes(make_level_nodes<1>(make_level_grid(domain.box, levels), {}),
                                      levels, 1.0);
    const auto neighbours = brute_force_neighbours(p, domain.box, 2.0);
    const auto exact =
        partition_of_unity_error(p, p.size(), neighbours, domain.box, KernelType::cubic);
    EXPECT_TRUE(close_abs(exact.value, 0.0, 1e-14, "unity error on the lattice"));
    p.m[3] *= 2.0;
    const auto bumped =
        partition_of_unity_error(p, p.size(), neighbours, domain.box, KernelType::cubic);
    EXPECT_TRUE(close_rel(bumped.value, (2.0 / 3.0) / eta, 1e-13, "unity error, doubled volume"));
    EXPECT_EQ(bumped.index, 3u);
  }
}

TEST(RegularizationTrigger, DecidesInOrder) {
  RegularizationTrigger t{.interval = 5, .max_displacement = 0.25, .max_unity_error = 0.02};
  EXPECT_EQ(t.decide(5, 0.0, 0.0), TriggerReason::interval);
  EXPECT_EQ(t.decide(4, 0.3, 0.5), TriggerReason::displacement);
  EXPECT_EQ(t.decide(4, 0.2, 0.03), TriggerReason::unity_error);
  EXPECT_EQ(t.decide(4, 0.2, 0.01), TriggerReason::none);
  const RegularizationTrigger off{.interval = 0};
  EXPECT_EQ(off.decide(1000, 10.0, 10.0), TriggerReason::none);
  EXPECT_FALSE(off.uses_displacement());
  EXPECT_THROW((RegularizationTrigger{.interval = -1}.validate()), std::invalid_argument);
  EXPECT_THROW((RegularizationTrigger{.max_displacement = -0.1}.validate()), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
