// Reading snapshots back for restarts and analysis (snapshot.hpp documents the layout).

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"
#include "io/snapshot_fields.hpp"
#include "io/snapshot_names.hpp"

#include <shockbench/solver/io/snapshot.hpp>

namespace shockbench::solver {
namespace {

using hdf5::Location;
namespace names = snapshot_names;

bool is_one_of(const std::string& key, std::span<const char* const> keys) {
  return std::any_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; });
}

// Attributes of a group except those the reader maps to named fields.
AttributeList read_other_attributes(const Location& g, std::span<const char* const> skip) {
  AttributeList list;
  for (const auto& name : hdf5::attribute_names(g))
    if (!is_one_of(name, skip)) list.emplace_back(name, hdf5::read_attribute(g, name));
  return list;
}

std::vector<double> read_dim_values(const Location& h, const char* name, int dim) {
  std::vector<double> v = hdf5::read_double_array(h, name);
  if (v.size() != static_cast<std::size_t>(dim))
    throw std::runtime_error("attribute " + h.path + ":" + name + " has " + std::to_string(v.size())
                             + " values, expected " + std::to_string(dim));
  return v;
}

// Reads /Header; returns the particle count.
template <int Dim>
std::size_t read_header(const Location& root, SnapshotMetadata<Dim>& md) {
  hdf5::Handle g = hdf5::open_group(root, "Header");
  const Location h{g.get(), "/Header"};
  const std::int64_t dim = hdf5::read_int64(h, names::dimension);
  if (dim != Dim)
    throw std::runtime_error("holds a snapshot of dimension " + std::to_string(dim)
                             + " (/Header:Dimension), expected " + std::to_string(Dim));
  const std::vector<std::int64_t> count = hdf5::read_int64_array(h, "NumPart_ThisFile");
  if (count.empty() || count[0] < 0)
    throw std::runtime_error("attribute /Header:NumPart_ThisFile has no valid gas count");
  md.time = hdf5::read_double(h, "Time");
  const auto lo = read_dim_values(h, names::box_lo, Dim);
  const auto hi = read_dim_values(h, names::box_hi, Dim);
  const std::vector<std::int64_t> periodic = hdf5::read_int64_array(h, names::periodic);
  if (periodic.size() != static_cast<std::size_t>(Dim))
    throw std::runtime_error("attribute /Header:Periodic has " + std::to_string(periodic.size())
                             + " values, expected " + std::to_string(Dim));
  for (int k = 0; k < Dim; ++k) {
    md.box.lo[k] = lo[k];
    md.box.hi[k] = hi[k];
    md.box.periodic[k] = periodic[k] != 0;
  }
  return static_cast<std::size_t>(count[0]);
}

template <int Dim>
void read_provenance(const Location& root, SnapshotMetadata<Dim>& md) {
  {
    hdf5::Handle g = hdf5::open_group(root, "Parameters");
    md.parameters = hdf5::read_attributes(Location{g.get(), "/Parameters"});
  }
  {
    hdf5::Handle g = hdf5::open_group(root, "HydroScheme");
    const Location s{g.get(), "/HydroScheme"};
    md.scheme_name = hdf5::read_string(s, names::scheme);
    md.scheme_reference = hdf5::read_string(s, names::paper);
    md.kernel = hdf5::read_string(s, names::kernel);
    md.eta = hdf5::read_double(s, names::eta);
    md.cfl = hdf5::read_double(s, names::cfl);
    md.scheme_parameters = read_other_attributes(s, names::hydro_scheme_keys);
  }
  {
    hdf5::Handle g = hdf5::open_group(root, "Code");
    const Location c{g.get(), "/Code"};
    md.code_name = hdf5::read_string(c, names::code);
    md.code_version = hdf5::read_string(c, names::code_version);
    md.git_commit = hdf5::read_string(c, names::git_revision);
    md.build_flags = hdf5::read_string(c, names::build_flags);
  }
  {
    hdf5::Handle g = hdf5::open_group(root, "RunState");
    const Location r{g.get(), "/RunState"};
    md.step = hdf5::read_int64(r, names::step);
    md.dt = hdf5::read_double(r, names::time_step);
    md.next_output_index = hdf5::read_int64(r, names::next_output);
    md.run_state = read_other_attributes(r, names::run_state_keys);
  }
  // Every other root group that is a group is a free-form extra group.
  for (const auto& name : hdf5::link_names(root)) {
    if (is_one_of(name, snapshot_detail::reserved_groups)) continue;
    if (name.rfind(snapshot_detail::departed_group, 0) == 0) continue;  // read_snapshot's
    hdf5::Handle object(H5Oopen(root.id, name.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.valid() || H5Iget_type(object.get()) != H5I_GROUP) continue;
    const Location group{object.get(), root.child(name)};
    AttributeGroup& extra = md.extra_groups.emplace_back();
    extra.name = name;
    extra.attributes = hdf5::read_attributes(group);
    for (const auto& array : hdf5::link_names(group)) {
      hdf5::Handle member(H5Oopen(group.id, array.c_str(), H5P_DEFAULT), H5Oclose);
      if (!member.valid() || H5Iget_type(member.get()) != H5I_DATASET) continue;
      extra.arrays.emplace_back(array, hdf5::read_double_dataset(group, array));
    }
  }
}

// n: the count the header gives (checked against Coordinates before allocating, so a corrupt
// count cannot trigger a huge allocation); for a departed group, whatever Coordinates holds.
template <int Dim>
void read_particles(const Location& root, std::size_t n, ParticleSet<Dim>& particles,
                    const std::string& group = "PartType0", bool count_from_data = false) {
  hdf5::Handle g = hdf5::open_group(root, group);
  const Location part{g.get(), "/" + group};
  const std::vector<hsize_t> shape = hdf5::dataset_shape(part, "Coordinates");
  if (count_from_data && shape.size() == 2) n = static_cast<std::size_t>(shape[0]);
  if (shape != std::vector<hsize_t>{n, snapshot_detail::vector_columns})
    throw std::runtime_error("dataset /" + group + "/Coordinates does not have shape "
                             + std::to_string(n) + " x 3"
                             + (count_from_data ? "" : " (NumPart_ThisFile)"));
  particles.resize(n);
  std::vector<double> rows;
  auto read_one = [&](const auto& spec) {
    auto& field = particles.*(spec.member);
    using T = typename std::remove_cvref_t<decltype(field)>::value_type;
    if constexpr (std::is_same_v<T, Vec<Dim>>) {
      rows.resize(n * snapshot_detail::vector_columns);
      hdf5::read_dataset(part, spec.name, rows.data(), n, snapshot_detail::vector_columns,
                         H5T_NATIVE_DOUBLE);
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k) field[i][k] = rows[i * snapshot_detail::vector_columns + k];
    } else {
      hdf5::read_dataset(part, spec.name, field.data(), n, 0,
                         snapshot_detail::Hdf5Type<T>::memory());
    }
  };
  std::apply([&](const auto&... spec) { (read_one(spec), ...); },
             snapshot_detail::snapshot_fields<Dim>());
}

}  // namespace

template <int Dim>
Snapshot<Dim> read_snapshot(const std::filesystem::path& path) {
  const hdf5::ErrorPrintingOff quiet;
  try {
    hdf5::Handle file = hdf5::open_file(path, false);
    hdf5::Handle root_group = hdf5::group(H5Gopen2(file.get(), "/", H5P_DEFAULT), "opening /");
    const Location root{root_group.get(), "/"};
    Snapshot<Dim> snapshot;
    const std::size_t n = read_header(root, snapshot.metadata);
    read_provenance(root, snapshot.metadata);
    read_particles(root, n, snapshot.particles);
    for (std::size_t k = 0;; ++k) {
      const std::string group = snapshot_detail::departed_group + std::to_string(k);
      if (!hdf5::has_link(root, group)) break;
      read_particles(root, 0, snapshot.departed.emplace_back(), group, true);
    }
    return snapshot;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("snapshot " + path.string() + ": " + e.what());
  }
}

template Snapshot<1> read_snapshot<1>(const std::filesystem::path&);
template Snapshot<2> read_snapshot<2>(const std::filesystem::path&);
template Snapshot<3> read_snapshot<3>(const std::filesystem::path&);

}  // namespace shockbench::solver
