#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {
namespace {

TEST(ParticleSet, PermuteMovesEveryFieldTogetherAndDropsUnnamed) {
  ParticleSet<2> set;
  set.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    set.x[i] = Vec<2>(double(i), -double(i));
    set.m[i] = 10.0 + double(i);
    set.id[i] = static_cast<std::int64_t>(100 + i);
    set.level[i] = static_cast<std::uint8_t>(i);
  }
  const std::vector<std::size_t> order{3, 1, 0};
  set.permute(order);
  ASSERT_EQ(set.size(), 3u);
  set.check_consistent();
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(set.x[k][0], double(order[k]));
    EXPECT_EQ(set.m[k], 10.0 + double(order[k]));
    EXPECT_EQ(set.id[k], static_cast<std::int64_t>(100 + order[k]));
    EXPECT_EQ(set.level[k], order[k]);
  }
}

TEST(ParticleSet, ResizeStartsOmegaAtOneAndPushBackCopiesAllFields) {
  ParticleSet<3> set;
  set.resize(2);
  EXPECT_EQ(set.omega[1], 1.0);
  set.u[1] = 2.5;
  set.id[1] = 7;
  ParticleSet<3> other;
  other.push_back_from(set, 1);
  other.check_consistent();
  EXPECT_EQ(other.size(), 1u);
  EXPECT_EQ(other.u[0], 2.5);
  EXPECT_EQ(other.id[0], 7);
  EXPECT_EQ(other.omega[0], 1.0);
}

}  // namespace
}  // namespace shockbench::solver

namespace shockbench::solver {
namespace {

TEST(ParticleSet, ResizeZeroesTheVectorFieldsOfNewParticles) {
  ParticleSet<3> set;
  set.x.push_back(Vec<3>::Constant(7.0));  // leave garbage-prone storage behind
  set.resize(0);
  set.resize(64);
  for (std::size_t i = 0; i < 64; ++i) {
    EXPECT_EQ(set.x[i].squaredNorm(), 0.0);
    EXPECT_EQ(set.v[i].squaredNorm(), 0.0);
    EXPECT_EQ(set.a[i].squaredNorm(), 0.0);
  }
}

}  // namespace
}  // namespace shockbench::solver
