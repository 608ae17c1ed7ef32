// Snapshots: bit-for-bit round trip, SWIFT layout as h5py sees it, atomic writes.

#include <array>
#include <bit>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "support/snapshot_test_util.hpp"
#include <gtest/gtest.h>
#include <hdf5.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot.hpp>

namespace shockbench::solver {
namespace {

using test::ScratchDir;

template <typename Tag>
class SnapshotRoundTrip : public ::testing::Test {};
TYPED_TEST_SUITE(SnapshotRoundTrip, test::Dims);

TYPED_TEST(SnapshotRoundTrip, ReproducesEveryFieldBitForBitAndExcludesGhosts) {
  constexpr int Dim = TypeParam::value;
  const ScratchDir dir;
  const std::size_t n = 37, ghosts = 5;
  ParticleSet<Dim> particles = test::awkward_particles<Dim>(n + ghosts);
  const auto md = test::full_metadata<Dim>();
  write_snapshot(dir / "snap.h5", particles, n, md);

  const Snapshot<Dim> back = read_snapshot<Dim>(dir / "snap.h5");
  ASSERT_EQ(back.particles.size(), n);
  back.particles.check_consistent();
  EXPECT_TRUE(test::same_bits(particles, back.particles, n));
  EXPECT_FALSE(std::filesystem::exists(temporary_path(dir / "snap.h5")));
}

TYPED_TEST(SnapshotRoundTrip, ReproducesTheMetadata) {
  constexpr int Dim = TypeParam::value;
  const ScratchDir dir;
  const auto md = test::full_metadata<Dim>();
  write_snapshot(dir / "snap.h5", test::awkward_particles<Dim>(3), 3, md);
  const SnapshotMetadata<Dim> got = read_snapshot<Dim>(dir / "snap.h5").metadata;

  EXPECT_EQ(got.time, md.time);
  EXPECT_EQ(got.step, md.step);
  EXPECT_EQ(got.dt, md.dt);
  EXPECT_EQ(got.next_output_index, md.next_output_index);
  EXPECT_TRUE(test::same_list(got.run_state, md.run_state));
  for (int k = 0; k < Dim; ++k) {
    EXPECT_EQ(got.box.lo[k], md.box.lo[k]);
    EXPECT_EQ(got.box.hi[k], md.box.hi[k]);
    EXPECT_EQ(got.box.periodic[k], md.box.periodic[k]);
  }
  EXPECT_EQ(got.code_name, "ShockBench");
  EXPECT_EQ(got.code_version, md.code_version);
  EXPECT_EQ(got.git_commit, md.git_commit);
  EXPECT_EQ(got.build_flags, md.build_flags);
  EXPECT_EQ(got.scheme_name, md.scheme_name);
  EXPECT_EQ(got.scheme_reference, md.scheme_reference);
  EXPECT_EQ(got.kernel, md.kernel);
  EXPECT_EQ(got.eta, md.eta);
  EXPECT_EQ(got.cfl, md.cfl);
  EXPECT_TRUE(test::same_list(got.scheme_parameters, md.scheme_parameters));
  EXPECT_TRUE(test::same_list(got.parameters, md.parameters));
  ASSERT_EQ(got.extra_groups.size(), md.extra_groups.size());
  for (std::size_t g = 0; g < md.extra_groups.size(); ++g) {
    EXPECT_EQ(got.extra_groups[g].name, md.extra_groups[g].name);
    EXPECT_TRUE(test::same_list(got.extra_groups[g].attributes, md.extra_groups[g].attributes));
    // Arrays come back in order, bit for bit (-0.0 stays negative).
    ASSERT_EQ(got.extra_groups[g].arrays.size(), md.extra_groups[g].arrays.size());
    for (std::size_t a = 0; a < md.extra_groups[g].arrays.size(); ++a) {
      const auto& [name, values] = md.extra_groups[g].arrays[a];
      EXPECT_EQ(got.extra_groups[g].arrays[a].first, name);
      const auto& read = got.extra_groups[g].arrays[a].second;
      ASSERT_EQ(read.size(), values.size());
      for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(read[i]), std::bit_cast<std::uint64_t>(values[i]));
    }
  }
}

TEST(Snapshot, EmptySetRoundTrips) {
  const ScratchDir dir;
  ParticleSet<2> none;
  write_snapshot(dir / "empty.h5", none, 0, test::full_metadata<2>());
  EXPECT_EQ(read_snapshot<2>(dir / "empty.h5").particles.size(), 0u);
}

// --- Layout, checked with the HDF5 C API the way an h5py script addresses it. ---

struct H5File {
  explicit H5File(const std::filesystem::path& p)
      : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
  hid_t id;
};

std::vector<hsize_t> shape(hid_t file, const char* path) {
  const hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t s = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return dims;
}

// True if the dataset's or attribute's stored type equals `expected` (e.g. H5T_IEEE_F64LE).
bool dataset_type_is(hid_t file, const char* path, hid_t expected) {
  const hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return false;
  const hid_t t = H5Dget_type(d);
  const bool same = H5Tequal(t, expected) > 0;
  H5Tclose(t);
  H5Dclose(d);
  return same;
}

template <typename T>
std::vector<T> attribute(hid_t file, const char* object, const char* name, hid_t mem_type,
                         std::size_t count) {
  std::vector<T> out(count);
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return {};
  H5Aread(a, mem_type, out.data());
  H5Aclose(a);
  return out;
}

H5T_class_t attribute_class(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return H5T_NO_CLASS;
  const hid_t t = H5Aget_type(a);
  const H5T_class_t c = H5Tget_class(t);
  H5Tclose(t);
  H5Aclose(a);
  return c;
}

TYPED_TEST(SnapshotRoundTrip, LayoutIsSwiftsAsH5pySeesIt) {
  constexpr int Dim = TypeParam::value;
  const ScratchDir dir;
  const std::size_t n = 11;
  const auto md = test::full_metadata<Dim>();
  write_snapshot(dir / "snap.h5", test::awkward_particles<Dim>(n + 2), n, md);
  const H5File f(dir / "snap.h5");
  ASSERT_GE(f.id, 0);

  // The datasets named in the architecture and the restart fields (the brief's list).
  const std::vector<hsize_t> row{n}, rows3{n, 3};
  for (const char* v : {"Coordinates", "Velocities", "Accelerations"}) {
    const std::string path = std::string("/PartType0/") + v;
    EXPECT_EQ(shape(f.id, path.c_str()), rows3) << v;
    EXPECT_TRUE(dataset_type_is(f.id, path.c_str(), H5T_IEEE_F64LE)) << v;
  }
  for (const char* s :
       {"Masses", "SmoothingLengths", "Densities", "InternalEnergies", "Pressures",
        "ViscosityParameters", "InternalEnergyRates", "SoundSpeeds", "Omega", "ViscosityRates",
        "VelocityDivergences", "VelocityCurls", "VelocityDivergenceRates"}) {
    const std::string path = std::string("/PartType0/") + s;
    EXPECT_EQ(shape(f.id, path.c_str()), row) << s;
    EXPECT_TRUE(dataset_type_is(f.id, path.c_str(), H5T_IEEE_F64LE)) << s;
  }
  EXPECT_EQ(shape(f.id, "/PartType0/ParticleIDs"), row);
  EXPECT_TRUE(dataset_type_is(f.id, "/PartType0/ParticleIDs", H5T_STD_I64LE));
  EXPECT_EQ(shape(f.id, "/PartType0/Levels"), row);
  EXPECT_TRUE(dataset_type_is(f.id, "/PartType0/Levels", H5T_STD_U8LE));
  H5G_info_t info;
  const hid_t part = H5Gopen2(f.id, "/PartType0", H5P_DEFAULT);
  H5Gget_info(part, &info);
  H5Gclose(part);
  EXPECT_EQ(info.nlinks, 18u) << "one dataset per ParticleSet field, nothing else";

  // Coordinates are zero-padded beyond Dim.
  std::vector<double> xyz(n * 3, -1.0);
  const hid_t d = H5Dopen2(f.id, "/PartType0/Coordinates", H5P_DEFAULT);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data());
  H5Dclose(d);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = Dim; k < 3; ++k) EXPECT_EQ(xyz[i * 3 + k], 0.0);

  // Header: six particle types (only gas nonzero), box size padded with 1, dimension.
  const auto total =
      attribute<std::uint64_t>(f.id, "/Header", "NumPart_Total", H5T_NATIVE_UINT64, 6);
  EXPECT_EQ(total, (std::vector<std::uint64_t>{n, 0, 0, 0, 0, 0}));
  EXPECT_EQ(attribute<std::uint64_t>(f.id, "/Header", "NumPart_ThisFile", H5T_NATIVE_UINT64, 6),
            total);
  const auto box = attribute<double>(f.id, "/Header", "BoxSize", H5T_NATIVE_DOUBLE, 3);
  ASSERT_EQ(box.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(box[k], k < Dim ? md.box.hi[k] - md.box.lo[k] : 1.0) << "BoxSize " << k;
  EXPECT_EQ(attribute<int>(f.id, "/Header", "Dimension", H5T_NATIVE_INT, 1).at(0), Dim);
  EXPECT_EQ(attribute<double>(f.id, "/Header", "Time", H5T_NATIVE_DOUBLE, 1).at(0), md.time);
  EXPECT_EQ(attribute<int>(f.id, "/Header", "NumFilesPerSnapshot", H5T_NATIVE_INT, 1).at(0), 1);
  EXPECT_EQ(attribute<double>(f.id, "/Header", "Redshift", H5T_NATIVE_DOUBLE, 1).at(0), 0.0);
  EXPECT_EQ(attribute<double>(f.id, "/Header", "Scale-factor", H5T_NATIVE_DOUBLE, 1).at(0), 1.0);
  EXPECT_EQ(attribute_class(f.id, "/Header", "Code"), H5T_STRING);

  // Units of 1 in cgs: code units.
  for (const char* u :
       {"Unit mass in cgs (U_M)", "Unit length in cgs (U_L)", "Unit time in cgs (U_t)"})
    EXPECT_EQ(attribute<double>(f.id, "/Units", u, H5T_NATIVE_DOUBLE, 1).at(0), 1.0) << u;

  // Typed parameters; scheme and code groups.
  EXPECT_EQ(attribute_class(f.id, "/Parameters", "Hydro:gamma"), H5T_FLOAT);
  EXPECT_EQ(attribute_class(f.id, "/Parameters", "Case:name"), H5T_STRING);
  EXPECT_EQ(attribute_class(f.id, "/Parameters", "Resolution:n"), H5T_INTEGER);
  EXPECT_EQ(attribute<double>(f.id, "/HydroScheme", "Kernel eta", H5T_NATIVE_DOUBLE, 1).at(0), 1.2);
  EXPECT_EQ(attribute<double>(f.id, "/HydroScheme", "CFL parameter", H5T_NATIVE_DOUBLE, 1).at(0),
            0.3);
  EXPECT_EQ(attribute_class(f.id, "/HydroScheme", "Paper"), H5T_STRING);
  EXPECT_EQ(attribute_class(f.id, "/Code", "Git Revision"), H5T_STRING);
  EXPECT_EQ(attribute<std::int64_t>(f.id, "/RunState", "Step", H5T_NATIVE_INT64, 1).at(0), md.step);
  EXPECT_EQ(attribute<double>(f.id, "/RunState", "TimeStep", H5T_NATIVE_DOUBLE, 1).at(0), md.dt);

  // SWIFT unit exponents on a dataset: density is mass per Dim-volume.
  EXPECT_EQ(
      attribute<float>(f.id, "/PartType0/Densities", "U_L exponent", H5T_NATIVE_FLOAT, 1).at(0),
      -float(Dim));
}

// h5py (and the byte-string decoding yt applies to /Header Code), when Python has it.
TEST(Snapshot, OpensWithH5pyWhenAvailable) {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 with h5py not available";
  const ScratchDir dir;
  write_snapshot(dir / "snap.h5", test::awkward_particles<2>(9), 9, test::full_metadata<2>());
  const std::string script =
      "import h5py,sys\n"
      "f=h5py.File(sys.argv[1],'r')\n"
      "assert f['PartType0/Coordinates'].shape==(9,3)\n"
      "assert (f['PartType0/Coordinates'][:,2]==0).all()\n"
      "assert f['Header'].attrs['NumPart_Total'][0]==9\n"
      "assert f['Header'].attrs['Code'].decode('utf-8')=='ShockBench'\n"
      "assert list(f['Parameters'].attrs)[:2]==['Hydro:gamma','Case:name']\n"
      "assert f['PartType0/ParticleIDs'].dtype.name=='int64'\n";
  std::ofstream(dir / "check.py") << script;
  const std::string cmd =
      "/usr/bin/python3 " + (dir / "check.py").string() + " " + (dir / "snap.h5").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "h5py check failed";
}

// --- Atomic writes. ---

TEST(Snapshot, FailedWriteLeavesNoFileAtTheTarget) {
  const ScratchDir dir;
  const auto target = dir / "no_such_dir" / "snap.h5";
  EXPECT_THROW(write_snapshot(target, test::awkward_particles<1>(4), 4, test::full_metadata<1>()),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_FALSE(std::filesystem::exists(temporary_path(target)));
}

TEST(Snapshot, WriteFailingHalfwayKeepsThePreviousFile) {
  const ScratchDir dir;
  const auto target = dir / "snap.h5";
  write_snapshot(target, test::awkward_particles<1>(4), 4, test::full_metadata<1>());
  // A duplicated key is only found while /Parameters is written, after /Header: the temporary
  // file is half written when the exception leaves.
  auto bad = test::full_metadata<1>();
  bad.step = 99;
  bad.parameters.push_back({"Hydro:gamma", 1.4});
  EXPECT_THROW(write_snapshot(target, test::awkward_particles<1>(6), 6, bad),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(temporary_path(target)));
  const auto kept = read_snapshot<1>(target);
  EXPECT_EQ(kept.particles.size(), 4u);
  EXPECT_EQ(kept.metadata.step, test::full_metadata<1>().step);
}

TEST(Snapshot, RejectsBadArguments) {
  const ScratchDir dir;
  const auto p = test::awkward_particles<3>(2);
  EXPECT_THROW(write_snapshot(dir / "a.h5", p, 3, test::full_metadata<3>()), std::invalid_argument);
  auto reserved = test::full_metadata<3>();
  reserved.scheme_parameters.push_back({"Kernel eta", 1.0});
  EXPECT_THROW(write_snapshot(dir / "a.h5", p, 2, reserved), std::invalid_argument);
  auto group = test::full_metadata<3>();
  group.extra_groups.push_back({"Header", {}, {}});
  EXPECT_THROW(write_snapshot(dir / "a.h5", p, 2, group), std::invalid_argument);
  auto empty_key = test::full_metadata<3>();
  empty_key.run_state.push_back({"", 1.0});
  EXPECT_THROW(write_snapshot(dir / "a.h5", p, 2, empty_key), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.h5"));
}

}  // namespace
}  // namespace shockbench::solver
