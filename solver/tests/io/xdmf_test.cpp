// XDMF side files: well-formed XML whose every DataItem names an existing dataset of the
// snapshot with the stated shape and number type.

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/snapshot_test_util.hpp"
#include "support/xml_check.hpp"
#include <gtest/gtest.h>
#include <hdf5.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/io/xdmf.hpp>

namespace shockbench::solver {
namespace {

using test::ScratchDir;
using test::XmlElement;

XmlElement parse_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return test::XmlParser(text.str()).parse();
}

// Checks a DataItem against the HDF5 file it points to (resolved next to the .xmf file):
// relative file name, existing dataset, Dimensions equal to its shape, matching number type.
void check_data_item(const XmlElement& item, const std::filesystem::path& xmf_dir,
                     const std::string& h5_file, std::size_t n, bool vector) {
  ASSERT_EQ(item.attributes.at("Format"), "HDF");
  const std::string& ref = item.text;
  const auto colon = ref.find(':');
  ASSERT_NE(colon, std::string::npos) << ref;
  EXPECT_EQ(ref.substr(0, colon), h5_file) << "relative file name";
  const std::string dataset = ref.substr(colon + 1);
  const hid_t f = H5Fopen((xmf_dir / ref.substr(0, colon)).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << ref;
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0) << dataset;
  const hid_t space = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::string shape;
  for (std::size_t k = 0; k < dims.size(); ++k) shape += (k ? " " : "") + std::to_string(dims[k]);
  EXPECT_EQ(item.attributes.at("Dimensions"), shape) << dataset;
  EXPECT_EQ(dims.front(), n) << dataset;
  EXPECT_EQ(dims.size(), vector ? 2u : 1u) << dataset;
  const hid_t type = H5Dget_type(d);
  const bool is_float = H5Tget_class(type) == H5T_FLOAT;
  EXPECT_EQ(item.attributes.at("NumberType"), is_float ? "Float" : "Int") << dataset;
  EXPECT_EQ(item.attributes.at("Precision"), std::to_string(H5Tget_size(type))) << dataset;
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

void check_grid(const XmlElement& grid, const std::filesystem::path& xmf_dir,
                const std::string& h5_file, std::size_t n, double time) {
  EXPECT_EQ(grid.attributes.at("GridType"), "Uniform");
  EXPECT_EQ(std::strtod(grid.one("Time").attributes.at("Value").c_str(), nullptr), time);
  const XmlElement& topology = grid.one("Topology");
  EXPECT_EQ(topology.attributes.at("TopologyType"), "Polyvertex");
  EXPECT_EQ(topology.attributes.at("NumberOfElements"), std::to_string(n));
  const XmlElement& geometry = grid.one("Geometry");
  EXPECT_EQ(geometry.attributes.at("GeometryType"), "XYZ");
  check_data_item(geometry.one("DataItem"), xmf_dir, h5_file, n, true);
  std::set<std::string> names;
  for (const XmlElement* a : grid.all("Attribute")) {
    names.insert(a->attributes.at("Name"));
    const bool vector = a->attributes.at("AttributeType") == "Vector";
    EXPECT_EQ(a->attributes.at("Center"), "Node");
    check_data_item(a->one("DataItem"), xmf_dir, h5_file, n, vector);
  }
  EXPECT_EQ(names, (std::set<std::string>{"Density", "Pressure", "InternalEnergy",
                                          "SmoothingLength", "Velocity", "ParticleIDs"}));
}

TEST(Xdmf, SnapshotFileDescribesTheDatasets) {
  const ScratchDir dir;
  const std::size_t n = 21;
  const double time = 0.1 + 1e-17;
  write_snapshot(dir / "snap&1.h5", test::awkward_particles<2>(n), n, test::full_metadata<2>());
  write_xdmf_snapshot(dir / "snap.xmf", "snap&1.h5", n, 2, time);
  EXPECT_FALSE(std::filesystem::exists(temporary_path(dir / "snap.xmf")));
  const XmlElement root = parse_file(dir / "snap.xmf");
  EXPECT_EQ(root.name, "Xdmf");
  EXPECT_EQ(root.attributes.at("Version"), "3.0");
  check_grid(root.one("Domain").one("Grid"), dir.path(), "snap&1.h5", n, time);
}

TEST(Xdmf, SeriesIsATemporalCollectionInOrder) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir / "out");
  std::vector<XdmfEntry> entries;
  for (int s = 0; s < 3; ++s) {
    const std::size_t n = 5 + 3 * static_cast<std::size_t>(s);
    const std::string name = "snap_000" + std::to_string(s) + ".h5";
    write_snapshot(dir / "out" / name, test::awkward_particles<3>(n), n, test::full_metadata<3>());
    entries.push_back({name, n, 0.25 * s});
  }
  write_xdmf_series(dir / "out" / "run.xmf", entries, 3);
  const XmlElement root = parse_file(dir / "out" / "run.xmf");
  const XmlElement& collection = root.one("Domain").one("Grid");
  EXPECT_EQ(collection.attributes.at("GridType"), "Collection");
  EXPECT_EQ(collection.attributes.at("CollectionType"), "Temporal");
  const auto grids = collection.all("Grid");
  ASSERT_EQ(grids.size(), entries.size());
  for (std::size_t s = 0; s < entries.size(); ++s)
    check_grid(*grids[s], dir / "out", entries[s].h5_file, entries[s].n, entries[s].time);
}

TEST(Xdmf, ParsesWithPythonWhenAvailable) {
  if (std::system("/usr/bin/python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 not available";
  const ScratchDir dir;
  const std::vector<XdmfEntry> entries{{"a.h5", 3, 0.0}, {"b<&>.h5", 4, 1.5}};
  write_xdmf_series(dir / "run.xmf", entries, 1);
  const std::string cmd =
      "/usr/bin/python3 -c \"import sys,xml.etree.ElementTree as E; "
      "r=E.parse(sys.argv[1]).getroot(); "
      "g=r.find('Domain/Grid').findall('Grid'); "
      "assert len(g)==2 and g[1].find('Geometry/DataItem').text.startswith('b<&>.h5:')\" "
      + (dir / "run.xmf").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(Xdmf, RejectsBadArguments) {
  const ScratchDir dir;
  EXPECT_THROW(write_xdmf_snapshot(dir / "a.xmf", "/abs/snap.h5", 1, 1, 0.0),
               std::invalid_argument);
  EXPECT_THROW(write_xdmf_snapshot(dir / "a.xmf", "c:snap.h5", 1, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(write_xdmf_snapshot(dir / "a.xmf", "", 1, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(write_xdmf_snapshot(dir / "a.xmf", "snap.h5", 1, 4, 0.0), std::invalid_argument);
  const std::vector<XdmfEntry> bad{{"ok.h5", 1, 0.0}, {"/abs.h5", 1, 1.0}};
  EXPECT_THROW(write_xdmf_series(dir / "a.xmf", bad, 2), std::invalid_argument);
  EXPECT_THROW(write_xdmf_snapshot(dir / "no_dir" / "a.xmf", "snap.h5", 1, 1, 0.0),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.xmf"));
}

}  // namespace
}  // namespace shockbench::solver
