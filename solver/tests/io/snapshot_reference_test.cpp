// /Reference: the exact solution appended to a snapshot, read back unchanged.

#include <cstring>
#include <vector>

#include "support/snapshot_test_util.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/io/snapshot_reference.hpp>

namespace shockbench::solver {
namespace {

using test::ScratchDir;

std::vector<ReferenceColumn> columns(std::size_t n) {
  std::vector<ReferenceColumn> c{{"rho", {}}, {"u", {}}, {"p", {}}, {"e", {}}};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < c.size(); ++k) c[k].values.push_back(test::awkward(i, int(k), 0));
  return c;
}

JumpTable jumps() {
  return {{"rho", "u", "p", "v"},
          {{0.1 + 1e-16, "shock", {0.125, 2.0, 0.1, 0.0}, {0.265, 2.7, 0.303, 0.927}},
           {-1.0 / 3.0,
            "contact discontinuity",
            {0.265, 2.7, 0.303, 0.927},
            {0.426, 1.77, 0.303, 0.927}}}};
}

TEST(SnapshotReference, RoundTripsColumnsAndJumpsAndKeepsTheSnapshot) {
  const ScratchDir dir;
  const auto path = dir / "snap.h5";
  const std::size_t n = 13;
  const auto particles = test::awkward_particles<1>(n);
  write_snapshot(path, particles, n, test::full_metadata<1>());
  const auto cols = columns(n);
  const auto table = jumps();
  write_reference(path, cols, table);
  EXPECT_FALSE(std::filesystem::exists(temporary_path(dir / "snap.h5")));

  const ReferenceData back = read_reference(path);
  ASSERT_EQ(back.columns.size(), cols.size());
  for (std::size_t k = 0; k < cols.size(); ++k) {
    EXPECT_EQ(back.columns[k].name, cols[k].name) << "columns keep their order";
    ASSERT_EQ(back.columns[k].values.size(), n);
    EXPECT_EQ(std::memcmp(back.columns[k].values.data(), cols[k].values.data(), n * 8), 0);
  }
  EXPECT_EQ(back.jumps.state_names, table.state_names);
  ASSERT_EQ(back.jumps.jumps.size(), table.jumps.size());
  for (std::size_t j = 0; j < table.jumps.size(); ++j) {
    EXPECT_EQ(back.jumps.jumps[j].position, table.jumps[j].position);
    EXPECT_EQ(back.jumps.jumps[j].kind, table.jumps[j].kind);
    EXPECT_EQ(back.jumps.jumps[j].left, table.jumps[j].left);
    EXPECT_EQ(back.jumps.jumps[j].right, table.jumps[j].right);
  }
  // The particles are untouched and /Reference is not mistaken for an extra group.
  const auto snap = read_snapshot<1>(path);
  EXPECT_TRUE(test::same_bits(particles, snap.particles, n));
  EXPECT_EQ(snap.metadata.extra_groups.size(), test::full_metadata<1>().extra_groups.size());
}

TEST(SnapshotReference, WritingAgainReplacesIt) {
  const ScratchDir dir;
  const auto path = dir / "snap.h5";
  write_snapshot(path, test::awkward_particles<2>(5), 5, test::full_metadata<2>());
  write_reference(path, columns(5), jumps());
  const std::vector<ReferenceColumn> only{{"rho", std::vector<double>(5, 2.5)}};
  write_reference(path, only, JumpTable{});
  const ReferenceData back = read_reference(path);
  ASSERT_EQ(back.columns.size(), 1u);
  EXPECT_EQ(back.columns[0].values, only[0].values);
  EXPECT_TRUE(back.jumps.jumps.empty());
  EXPECT_TRUE(back.jumps.state_names.empty());
}

TEST(SnapshotReference, RejectsMismatchesAndLeavesTheFileAlone) {
  const ScratchDir dir;
  const auto path = dir / "snap.h5";
  write_snapshot(path, test::awkward_particles<3>(4), 4, test::full_metadata<3>());
  EXPECT_THROW(write_reference(path, columns(5), jumps()), std::invalid_argument);
  auto bad_jump = jumps();
  bad_jump.jumps[1].right.pop_back();
  EXPECT_THROW(write_reference(path, columns(4), bad_jump), std::invalid_argument);
  const std::vector<ReferenceColumn> twice{{"rho", std::vector<double>(4)},
                                           {"rho", std::vector<double>(4)}};
  EXPECT_THROW(write_reference(path, twice, jumps()), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(temporary_path(dir / "snap.h5")));
  try {
    read_reference(path);
    ADD_FAILURE() << "no /Reference expected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing group /Reference"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(write_reference(dir / "absent.h5", columns(4), jumps()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "absent.h5"));
}

}  // namespace
}  // namespace shockbench::solver
