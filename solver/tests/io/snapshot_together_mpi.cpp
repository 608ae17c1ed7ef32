// Snapshots the ranks write together (run by ctest through mpiexec with 1 to 4 ranks): the file
// holds what a serial write of the whole set in id order holds, bit for bit, whatever rank owns
// which particle, with domains that are empty; ranks that disagree on the metadata are refused.

#include <algorithm>
#include <filesystem>
#include <string>

#include "support/snapshot_test_util.hpp"
#include <gtest/gtest.h>
#include <unistd.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/parallel/domain_decomposition.hpp>

namespace shockbench::solver {
namespace {

const Communicator& world() {
  return Communicator::world();
}

// A folder every rank sees under the same name (the root's process id), emptied first.
class SharedFolder {
 public:
  explicit SharedFolder(const std::string& name) {
    const std::string pid = world().broadcast(std::to_string(::getpid()), 0);
    path_ = std::filesystem::temp_directory_path() / ("shockbench_" + name + "_" + pid);
    if (world().root()) {
      std::filesystem::remove_all(path_);
      std::filesystem::create_directories(path_);
    }
    world().barrier();
  }
  ~SharedFolder() {
    world().barrier();
    std::error_code ignored;
    if (world().root()) std::filesystem::remove_all(path_, ignored);
  }
  std::filesystem::path operator/(const std::string& file) const { return path_ / file; }

 private:
  std::filesystem::path path_;
};

// Every field awkward (test::awkward_particles), ids spread out and out of index order.
template <int Dim>
ParticleSet<Dim> scrambled_set(std::size_t n) {
  ParticleSet<Dim> all = test::awkward_particles<Dim>(n);
  for (std::size_t i = 0; i < n; ++i) all.id[i] = 5 + 3 * std::int64_t((i * 7) % n);
  return all;
}

// Rank r holds the particles of index i with i % K == r: nothing like a range of ids.
template <int Dim>
ParticleSet<Dim> strided_share(const ParticleSet<Dim>& all) {
  ParticleSet<Dim> mine;
  std::vector<double> packed;
  std::size_t k = 0;
  for (std::size_t i = std::size_t(world().rank()); i < all.size(); i += world().size()) {
    packed.clear();
    pack_particle(all, i, packed);
    mine.resize(k + 1);
    unpack_particle<Dim>(packed, mine, k++);
  }
  return mine;
}

template <int Dim>
ParticleSet<Dim> in_id_order(ParticleSet<Dim> set) {
  std::vector<std::size_t> order(set.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return set.id[a] < set.id[b]; });
  set.permute(order);
  return set;
}

template <int Dim>
void check_written_together(std::size_t n) {
  SharedFolder folder("together_" + std::to_string(Dim) + "d_" + std::to_string(n));
  const ParticleSet<Dim> all = scrambled_set<Dim>(n);
  const ParticleSet<Dim> mine = strided_share(all);
  const SnapshotMetadata<Dim> md = test::full_metadata<Dim>();
  const DomainDecomposition<Dim> d(world(), md.box);
  const IdBlock<Dim> block = d.id_block(mine, mine.size());
  // The blocks follow each other in id order and cover the set.
  ASSERT_EQ(block.total, n);
  const double here = double(block.particles.size());
  const auto sizes = world().all_gather(std::span<const double>(&here, 1));
  std::uint64_t before = 0;
  for (int r = 0; r < world().rank(); ++r) before += std::uint64_t(sizes[r][0]);
  EXPECT_EQ(block.first, before);
  for (std::size_t i = 1; i < block.particles.size(); ++i)
    EXPECT_LT(block.particles.id[i - 1], block.particles.id[i]);
  write_snapshot_together<Dim>(folder / "together.h5", block, md, world());
  if (world().root()) {
    const ParticleSet<Dim> expected = in_id_order(all);
    write_snapshot<Dim>(folder / "serial.h5", expected, n, md);
    const Snapshot<Dim> a = read_snapshot<Dim>(folder / "together.h5");
    const Snapshot<Dim> b = read_snapshot<Dim>(folder / "serial.h5");
    ASSERT_EQ(a.particles.size(), n);
    EXPECT_TRUE(test::same_bits(a.particles, expected, n));
    EXPECT_TRUE(test::same_bits(a.particles, b.particles, n));
    EXPECT_TRUE(test::same_list(a.metadata.run_state, b.metadata.run_state));
    EXPECT_TRUE(test::same_list(a.metadata.parameters, b.metadata.parameters));
    ASSERT_EQ(a.metadata.extra_groups.size(), b.metadata.extra_groups.size());
    for (std::size_t g = 0; g < a.metadata.extra_groups.size(); ++g)
      EXPECT_EQ(a.metadata.extra_groups[g].arrays, b.metadata.extra_groups[g].arrays);
    EXPECT_FALSE(std::filesystem::exists(temporary_path(folder / "together.h5")));
  }
}

TEST(SnapshotTogether, HoldsTheSerialFileOfTheWholeSetIn1D) {
  check_written_together<1>(1000);
}

TEST(SnapshotTogether, HoldsTheSerialFileOfTheWholeSetIn2D) {
  check_written_together<2>(1000);
}

TEST(SnapshotTogether, HoldsTheSerialFileOfTheWholeSetIn3D) {
  check_written_together<3>(1000);
}

TEST(SnapshotTogether, RanksWithoutParticlesTakePart) {
  check_written_together<3>(2);
}

TEST(SnapshotTogether, RanksThatDisagreeOnTheMetadataAreRefusedEverywhere) {
  if (!world().parallel()) GTEST_SKIP() << "needs two ranks";
  SharedFolder folder("together_disagree");
  const ParticleSet<2> mine = strided_share(scrambled_set<2>(100));
  SnapshotMetadata<2> md = test::full_metadata<2>();
  if (world().rank() == world().size() - 1) md.run_state.emplace_back("Mine", 1.0);
  const DomainDecomposition<2> d(world(), md.box);
  EXPECT_THROW(
      write_snapshot_together<2>(folder / "s.h5", d.id_block(mine, mine.size()), md, world()),
      std::logic_error);
  world().barrier();
  EXPECT_FALSE(std::filesystem::exists(folder / "s.h5"));
}

}  // namespace
}  // namespace shockbench::solver
