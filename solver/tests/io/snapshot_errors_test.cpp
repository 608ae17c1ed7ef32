// Reading bad snapshots: each failure is one std::runtime_error line naming the file and the
// object, and HDF5 prints nothing to stderr.

#include <fstream>
#include <string>
#include <vector>

#include "support/snapshot_test_util.hpp"
#include <gtest/gtest.h>
#include <hdf5.h>

#include <shockbench/solver/io/snapshot.hpp>

namespace shockbench::solver {
namespace {

using test::ScratchDir;

// Runs read_snapshot<Dim>(path) and checks that it throws std::runtime_error whose single-line
// message contains the file name and every one of `words`, with nothing on stderr.
template <int Dim>
::testing::AssertionResult fails_naming(const std::filesystem::path& path,
                                        std::vector<std::string> words) {
  words.push_back(path.string());
  ::testing::internal::CaptureStderr();
  std::string message;
  bool threw = false;
  try {
    read_snapshot<Dim>(path);
  } catch (const std::runtime_error& e) {
    threw = true;
    message = e.what();
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  if (!threw) return ::testing::AssertionFailure() << "no std::runtime_error";
  if (!err.empty()) return ::testing::AssertionFailure() << "stderr not empty: " << err;
  if (message.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "message spans lines: " << message;
  for (const auto& w : words)
    if (message.find(w) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << message << "' does not name '" << w << "'";
  return ::testing::AssertionSuccess() << message;
}

// Writes a good 2D snapshot and returns its path.
std::filesystem::path good_snapshot(const ScratchDir& dir, std::size_t n = 8) {
  const auto path = dir / "snap.h5";
  write_snapshot(path, test::awkward_particles<2>(n), n, test::full_metadata<2>());
  return path;
}

// Opens the file read-write and lets `edit` change it.
template <typename F>
void edit_file(const std::filesystem::path& path, F edit) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}

TEST(SnapshotErrors, MissingFile) {
  const ScratchDir dir;
  EXPECT_TRUE(fails_naming<2>(dir / "absent.h5", {"not found"}));
}

TEST(SnapshotErrors, NotAnHdf5File) {
  const ScratchDir dir;
  std::ofstream(dir / "text.h5") << "this is a text file, not HDF5\n";
  EXPECT_TRUE(fails_naming<2>(dir / "text.h5", {"not an HDF5 file"}));
  std::ofstream(dir / "empty.h5");
  EXPECT_TRUE(fails_naming<2>(dir / "empty.h5", {"not an HDF5 file"}));
}

TEST(SnapshotErrors, TruncatedFile) {
  const ScratchDir dir;
  const auto path = good_snapshot(dir, 2000);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  EXPECT_TRUE(fails_naming<2>(path, {}));
}

TEST(SnapshotErrors, OtherDimension) {
  const ScratchDir dir;
  const auto path = good_snapshot(dir);
  EXPECT_TRUE(fails_naming<3>(path, {"dimension 2", "/Header:Dimension", "expected 3"}));
  EXPECT_TRUE(fails_naming<1>(path, {"dimension 2", "expected 1"}));
}

TEST(SnapshotErrors, MissingDataset) {
  const ScratchDir dir;
  const auto path = good_snapshot(dir);
  edit_file(path, [](hid_t f) { H5Ldelete(f, "/PartType0/Omega", H5P_DEFAULT); });
  EXPECT_TRUE(fails_naming<2>(path, {"missing dataset /PartType0/Omega"}));
}

TEST(SnapshotErrors, MissingGroupAndAttribute) {
  const ScratchDir dir;
  const auto path = good_snapshot(dir);
  edit_file(path, [](hid_t f) { H5Adelete_by_name(f, "/RunState", "TimeStep", H5P_DEFAULT); });
  EXPECT_TRUE(fails_naming<2>(path, {"/RunState:TimeStep"}));
  edit_file(path, [](hid_t f) { H5Ldelete(f, "/HydroScheme", H5P_DEFAULT); });
  EXPECT_TRUE(fails_naming<2>(path, {"missing group /HydroScheme"}));
}

// Replaces /PartType0/<name> by a dataset of `rows` x `cols` values of `type`.
void replace_dataset(hid_t f, const char* name, hsize_t rows, hsize_t cols, hid_t type) {
  const std::string path = std::string("/PartType0/") + name;
  H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
  const hid_t d = H5Dcreate2(f, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dclose(d);
  H5Sclose(space);
}

TEST(SnapshotErrors, WrongSizeShapeOrType) {
  const ScratchDir dir;
  auto path = good_snapshot(dir);
  edit_file(path, [](hid_t f) { replace_dataset(f, "Densities", 7, 0, H5T_IEEE_F64LE); });
  EXPECT_TRUE(fails_naming<2>(path, {"/PartType0/Densities", "shape 7", "expected 8"}));

  path = good_snapshot(dir);
  edit_file(path, [](hid_t f) { replace_dataset(f, "Velocities", 8, 2, H5T_IEEE_F64LE); });
  EXPECT_TRUE(fails_naming<2>(path, {"/PartType0/Velocities", "8 x 2", "8 x 3"}));

  path = good_snapshot(dir);
  edit_file(path, [](hid_t f) { replace_dataset(f, "ParticleIDs", 8, 0, H5T_IEEE_F64LE); });
  EXPECT_TRUE(fails_naming<2>(path, {"/PartType0/ParticleIDs", "float", "integer"}));

  // A count that disagrees with the datasets is caught before any allocation.
  path = good_snapshot(dir);
  edit_file(path, [](hid_t f) {
    const std::uint64_t huge[6] = {std::uint64_t{1} << 60, 0, 0, 0, 0, 0};
    // Through the open group: HDF5 1.10 fails to write a densely stored attribute opened
    // with H5Aopen_by_name.
    const hid_t g = H5Gopen2(f, "/Header", H5P_DEFAULT);
    const hid_t a = H5Aopen(g, "NumPart_ThisFile", H5P_DEFAULT);
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_UINT64, huge), 0);
    H5Aclose(a);
    H5Gclose(g);
  });
  EXPECT_TRUE(fails_naming<2>(path, {"/PartType0/Coordinates", "NumPart_ThisFile"}));
}

}  // namespace
}  // namespace shockbench::solver
