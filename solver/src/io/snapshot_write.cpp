// Writing snapshots in SWIFT's layout (snapshot.hpp documents the layout).

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <variant>
#include <vector>

#include "io/hdf5_util.hpp"
#include "io/snapshot_fields.hpp"
#include "io/snapshot_names.hpp"
#include "parallel/collective_hdf5.hpp"

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot.hpp>

namespace shockbench::solver {
namespace {

using hdf5::Location;
namespace names = snapshot_names;

// How the ranks share a file: rows [first, first + n) of each particle dataset of `total` rows
// are this rank's, and the root alone fills the datasets there is one copy of (extra groups).
// One writer: all rows, default property lists.
struct Sharing {
  hid_t access = H5P_DEFAULT;
  hid_t transfer = H5P_DEFAULT;
  std::uint64_t first = 0;
  std::uint64_t total = 0;
  bool root = true;
};

// Keys the writer sets itself in a group must not also come from the caller's list.
void check_no_reserved(const AttributeList& list, std::span<const char* const> reserved,
                       const char* group) {
  for (const auto& [key, value] : list)
    for (const char* r : reserved)
      if (key == r)
        throw std::invalid_argument(std::string("metadata key '") + key + "' is reserved in /"
                                    + group);
}

template <int Dim>
void validate(const SnapshotMetadata<Dim>& md) {
  check_no_reserved(md.scheme_parameters, names::hydro_scheme_keys, "HydroScheme");
  check_no_reserved(md.run_state, names::run_state_keys, "RunState");
  std::set<std::string> seen;
  for (const auto& g : md.extra_groups) {
    if (g.name.empty() || g.name.find('/') != std::string::npos || g.name == ".")
      throw std::invalid_argument("extra group name '" + g.name
                                  + "' must be non-empty and contain no '/'");
    for (const char* r : snapshot_detail::reserved_groups)
      if (g.name == r) throw std::invalid_argument("extra group name '" + g.name + "' is reserved");
    if (g.name.rfind(snapshot_detail::departed_group, 0) == 0)
      throw std::invalid_argument("extra group name '" + g.name + "' is reserved (departed sets)");
    if (!seen.insert(g.name).second)
      throw std::invalid_argument("extra group name '" + g.name + "' appears twice");
    std::set<std::string> arrays;
    for (const auto& [name, values] : g.arrays) {
      if (name.empty() || name.find('/') != std::string::npos || !arrays.insert(name).second)
        throw std::invalid_argument("array name '" + name + "' of extra group '" + g.name
                                    + "' must be non-empty, unique and contain no '/'");
    }
  }
}

// Box extent padded to 3 values for tools; 1 in unused directions (SWIFT's 1D/2D examples).
template <int Dim>
std::array<double, 3> box_size(const Box<Dim>& box) {
  std::array<double, 3> size{1.0, 1.0, 1.0};
  for (int k = 0; k < Dim; ++k) size[k] = box.hi[k] - box.lo[k];
  return size;
}

template <int Dim>
void write_header(const Location& root, std::size_t n, const SnapshotMetadata<Dim>& md) {
  hdf5::Handle g = hdf5::create_group(root, "Header");
  const Location h{g.get(), "/Header"};
  const std::array<std::uint64_t, 6> count{n, 0, 0, 0, 0, 0};
  const std::array<std::uint32_t, 6> high_word{};
  const std::array<double, 6> mass_table{};
  hdf5::write_array_attribute(h, "NumPart_ThisFile", std::span<const std::uint64_t>(count));
  hdf5::write_array_attribute(h, "NumPart_Total", std::span<const std::uint64_t>(count));
  hdf5::write_array_attribute(h, "NumPart_Total_HighWord",
                              std::span<const std::uint32_t>(high_word));
  hdf5::write_array_attribute(h, "MassTable", std::span<const double>(mass_table));
  hdf5::write_attribute(h, "Time", AttributeValue(md.time));
  hdf5::write_attribute(h, "Redshift", AttributeValue(0.0));
  hdf5::write_attribute(h, "Scale-factor", AttributeValue(1.0));
  const auto size = box_size(md.box);
  hdf5::write_array_attribute(h, "BoxSize", std::span<const double>(size));
  hdf5::write_attribute(h, names::dimension, Dim);
  hdf5::write_attribute(h, "Code", AttributeValue(md.code_name));
  hdf5::write_attribute(h, "NumFilesPerSnapshot", 1);
  hdf5::write_attribute(h, "ThisFile", 0);
  std::array<double, Dim> lo, hi;
  std::array<std::int64_t, Dim> periodic;
  for (int k = 0; k < Dim; ++k) {
    lo[k] = md.box.lo[k];
    hi[k] = md.box.hi[k];
    periodic[k] = md.box.periodic[k] ? 1 : 0;
  }
  hdf5::write_array_attribute(h, names::box_lo, std::span<const double>(lo));
  hdf5::write_array_attribute(h, names::box_hi, std::span<const double>(hi));
  hdf5::write_array_attribute(h, names::periodic, std::span<const std::int64_t>(periodic));
}

// Groups tools expect: units (all 1: code units), and a non-cosmological run.
template <int Dim>
void write_tool_groups(const Location& root, const Box<Dim>& box) {
  for (const char* name : {"Units", "InternalCodeUnits"}) {
    hdf5::Handle g = hdf5::create_group(root, name);
    const Location u{g.get(), root.child(name)};
    for (const char* unit :
         {"Unit mass in cgs (U_M)", "Unit length in cgs (U_L)", "Unit time in cgs (U_t)",
          "Unit current in cgs (U_I)", "Unit temperature in cgs (U_T)"})
      hdf5::write_attribute(u, unit, AttributeValue(1.0));
  }
  {
    hdf5::Handle g = hdf5::create_group(root, "Cosmology");
    const Location c{g.get(), "/Cosmology"};
    hdf5::write_attribute(c, "Cosmological run", 0);
    hdf5::write_attribute(c, "Redshift", AttributeValue(0.0));
    hdf5::write_attribute(c, "Scale-factor", AttributeValue(1.0));
  }
  {
    hdf5::Handle g = hdf5::create_group(root, "Policy");
    const Location p{g.get(), "/Policy"};
    hdf5::write_attribute(p, "cosmological integration", 0);
    hdf5::write_attribute(p, "hydro", 1);
  }
  {
    // yt reads one periodicity flag for all directions.
    const bool all_periodic =
        std::all_of(box.periodic.begin(), box.periodic.end(), [](bool b) { return b; });
    hdf5::Handle g = hdf5::create_group(root, "RuntimePars");
    hdf5::write_attribute(Location{g.get(), "/RuntimePars"}, "PeriodicBoundariesOn",
                          all_periodic ? 1 : 0);
  }
  hdf5::create_group(root, "SubgridScheme");
}

template <int Dim>
void write_provenance(const Location& root, const SnapshotMetadata<Dim>& md,
                      const Sharing& sharing) {
  {
    hdf5::Handle g = hdf5::create_group(root, "Parameters");
    hdf5::write_attributes(Location{g.get(), "/Parameters"}, md.parameters);
  }
  {
    hdf5::Handle g = hdf5::create_group(root, "HydroScheme");
    const Location s{g.get(), "/HydroScheme"};
    hdf5::write_attribute(s, names::scheme, AttributeValue(md.scheme_name));
    hdf5::write_attribute(s, names::paper, AttributeValue(md.scheme_reference));
    hdf5::write_attribute(s, names::kernel, AttributeValue(md.kernel));
    hdf5::write_attribute(s, names::eta, AttributeValue(md.eta));
    hdf5::write_attribute(s, names::cfl, AttributeValue(md.cfl));
    hdf5::write_attributes(s, md.scheme_parameters);
  }
  {
    hdf5::Handle g = hdf5::create_group(root, "Code");
    const Location c{g.get(), "/Code"};
    hdf5::write_attribute(c, names::code, AttributeValue(md.code_name));
    hdf5::write_attribute(c, names::code_version, AttributeValue(md.code_version));
    hdf5::write_attribute(c, names::git_revision, AttributeValue(md.git_commit));
    hdf5::write_attribute(c, names::build_flags, AttributeValue(md.build_flags));
    unsigned major = 0, minor = 0, release = 0;
    H5get_libversion(&major, &minor, &release);
    hdf5::write_attribute(c, "HDF5 library version",
                          AttributeValue(std::to_string(major) + "." + std::to_string(minor) + "."
                                         + std::to_string(release)));
  }
  {
    hdf5::Handle g = hdf5::create_group(root, "RunState");
    const Location r{g.get(), "/RunState"};
    hdf5::write_attribute(r, names::step, AttributeValue(md.step));
    hdf5::write_attribute(r, names::time, AttributeValue(md.time));
    hdf5::write_attribute(r, names::time_step, AttributeValue(md.dt));
    hdf5::write_attribute(r, names::next_output, AttributeValue(md.next_output_index));
    hdf5::write_attributes(r, md.run_state);
  }
  for (const auto& extra : md.extra_groups) {
    hdf5::Handle g = hdf5::create_group(root, extra.name);
    const Location group{g.get(), root.child(extra.name)};
    hdf5::write_attributes(group, extra.attributes);
    for (const auto& [name, values] : extra.arrays) {
      hdf5::write_dataset_rows(group, name, values.data(), 0, sharing.root ? values.size() : 0,
                               values.size(), 0, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                               sharing.transfer);
    }
  }
}

// SWIFT's per-dataset unit description, which swiftsimio turns into unyt units.
void write_unit_attributes(const Location& d, const snapshot_detail::UnitExponents& e,
                           const char* description) {
  hdf5::write_attribute(d, "U_M exponent", e.mass);
  hdf5::write_attribute(d, "U_L exponent", e.length);
  hdf5::write_attribute(d, "U_t exponent", e.time);
  hdf5::write_attribute(d, "U_I exponent", 0.0f);
  hdf5::write_attribute(d, "U_T exponent", 0.0f);
  hdf5::write_attribute(d, "h-scale exponent", 0.0f);
  hdf5::write_attribute(d, "a-scale exponent", 0.0f);
  hdf5::write_attribute(d, "Conversion factor to CGS (not including cosmological corrections)",
                        AttributeValue(1.0));
  hdf5::write_attribute(d, "Conversion factor to physical CGS (including cosmological corrections)",
                        AttributeValue(1.0));
  std::string expression;
  for (const auto& [symbol, exponent] :
       {std::pair{"U_M", e.mass}, std::pair{"U_L", e.length}, std::pair{"U_t", e.time}}) {
    if (exponent != 0.0f) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%s^%g ", symbol, static_cast<double>(exponent));
      expression += buffer;
    }
  }
  hdf5::write_attribute(d, "Expression for physical CGS units",
                        AttributeValue(expression.empty() ? std::string("[ - ] ") : expression));
  hdf5::write_attribute(d, "Description", description);
  hdf5::write_attribute(d, "Lossy compression filter", "None");
  hdf5::write_attribute(d, "Value stored as physical", 1);
  hdf5::write_attribute(d, "Property can be converted to comoving", 0);
}

template <int Dim>
void write_particles(const Location& root, const ParticleSet<Dim>& particles, std::size_t n,
                     const Sharing& sharing, const std::string& group = "PartType0") {
  hdf5::Handle g = hdf5::create_group(root, group);
  const Location part{g.get(), "/" + group};
  std::vector<double> rows;  // N x 3 buffer of a vector field, reused
  auto write_one = [&](const auto& spec) {
    const auto& field = particles.*(spec.member);
    using T = typename std::remove_cvref_t<decltype(field)>::value_type;
    hdf5::Handle dset;
    if constexpr (std::is_same_v<T, Vec<Dim>>) {
      rows.assign(n * snapshot_detail::vector_columns, 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k) rows[i * snapshot_detail::vector_columns + k] = field[i][k];
      dset = hdf5::write_dataset_rows(part, spec.name, rows.data(), sharing.first, n, sharing.total,
                                      snapshot_detail::vector_columns, H5T_IEEE_F64LE,
                                      H5T_NATIVE_DOUBLE, sharing.transfer);
    } else {
      using Type = snapshot_detail::Hdf5Type<T>;
      dset =
          hdf5::write_dataset_rows(part, spec.name, field.data(), sharing.first, n, sharing.total,
                                   0, Type::file(), Type::memory(), sharing.transfer);
    }
    write_unit_attributes(Location{dset.get(), part.child(spec.name)}, spec.units,
                          spec.description);
  };
  std::apply([&](const auto&... spec) { (write_one(spec), ...); },
             snapshot_detail::snapshot_fields<Dim>());
}

template <int Dim>
void write_file(const std::filesystem::path& path, const ParticleSet<Dim>& particles, std::size_t n,
                const SnapshotMetadata<Dim>& md, std::span<const ParticleSet<Dim>> departed,
                const Sharing& sharing) {
  hdf5::Handle file = hdf5::create_file(path, sharing.access);
  hdf5::Handle root_group = hdf5::group(H5Gopen2(file.get(), "/", H5P_DEFAULT), "opening /");
  const Location root{root_group.get(), "/"};
  write_header(root, sharing.total, md);
  write_tool_groups(root, md.box);
  write_provenance(root, md, sharing);
  write_particles(root, particles, n, sharing);
  for (std::size_t k = 0; k < departed.size(); ++k) {
    const Sharing alone{H5P_DEFAULT, H5P_DEFAULT, 0, departed[k].size(), true};
    write_particles(root, departed[k], departed[k].size(), alone,
                    snapshot_detail::departed_group + std::to_string(k));
  }
  root_group.close("/");
  file.close("the file");
}

// The metadata as text, every double in hexadecimal (exact), to check that the ranks writing a
// file together agree on it: HDF5 takes the attributes from one of them.
void add_list(std::string& out, const AttributeList& list) {
  char buffer[64];
  for (const auto& [key, value] : list) {
    out += key;
    out += '=';
    if (const auto* text = std::get_if<std::string>(&value)) {
      out += *text;
    } else if (const auto* number = std::get_if<double>(&value)) {
      std::snprintf(buffer, sizeof buffer, "%a", *number);
      out += buffer;
    } else {
      out += std::to_string(std::get<std::int64_t>(value));
    }
    out += '\n';
  }
}

template <int Dim>
std::string digest(const SnapshotMetadata<Dim>& md) {
  AttributeList state{{"time", md.time}, {"step", md.step},
                      {"dt", md.dt},     {"next", md.next_output_index},
                      {"eta", md.eta},   {"cfl", md.cfl}};
  for (int k = 0; k < Dim; ++k) {
    state.emplace_back("lo", md.box.lo[k]);
    state.emplace_back("hi", md.box.hi[k]);
    state.emplace_back("periodic", std::int64_t(md.box.periodic[k]));
  }
  for (const std::string* text : {&md.code_name, &md.code_version, &md.git_commit, &md.build_flags,
                                  &md.scheme_name, &md.scheme_reference, &md.kernel})
    state.emplace_back("text", *text);
  std::string out;
  add_list(out, state);
  add_list(out, md.run_state);
  add_list(out, md.scheme_parameters);
  add_list(out, md.parameters);
  for (const auto& g : md.extra_groups) {
    out += "[" + g.name + "]\n";
    add_list(out, g.attributes);
    for (const auto& [name, values] : g.arrays) {
      AttributeList array;
      for (const double v : values) array.emplace_back(name, v);
      add_list(out, array);
    }
  }
  return out;
}

}  // namespace

template <int Dim>
void write_snapshot(const std::filesystem::path& path, const ParticleSet<Dim>& particles,
                    std::size_t n_write, const SnapshotMetadata<Dim>& metadata,
                    std::span<const ParticleSet<Dim>> departed) {
  particles.check_consistent();
  for (const auto& set : departed) set.check_consistent();
  if (n_write > particles.size())
    throw std::invalid_argument("write_snapshot: n_write = " + std::to_string(n_write)
                                + " must be at most the particle count "
                                + std::to_string(particles.size()));
  validate(metadata);
  const hdf5::ErrorPrintingOff quiet;
  try {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
      write_file(tmp, particles, n_write, metadata, departed, Sharing{.total = n_write});
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("snapshot " + path.string() + ": " + e.what());
  }
}

template <int Dim>
void write_snapshot_together(const std::filesystem::path& path, const IdBlock<Dim>& block,
                             const SnapshotMetadata<Dim>& metadata, const Communicator& comm) {
  block.particles.check_consistent();
  validate(metadata);
  const std::string mine = digest(metadata);
  if (comm.any(comm.broadcast(mine, 0) != mine))
    throw std::logic_error("snapshot " + path.string()
                           + ": the ranks writing it together hold different metadata");
  if (!comm.parallel()) {
    write_snapshot(path, block.particles, block.particles.size(), metadata);
    return;
  }
  if (!collective_hdf5_available())
    throw std::logic_error("snapshot " + path.string()
                           + ": writing from several ranks needs parallel HDF5 in the build");
  const hdf5::ErrorPrintingOff quiet;
  // Every rank opens the root's temporary file; the root alone renames it once all have closed.
  const std::filesystem::path tmp = comm.broadcast(temporary_path(path).string(), 0);
  std::string failure;
  try {
    const hdf5::Handle access =
        hdf5::plist(collective_file_access(comm), "creating MPI-IO file access");
    const hdf5::Handle transfer = hdf5::plist(collective_transfer(), "creating transfers");
    const Sharing sharing{access.get(), transfer.get(), block.first, block.total, comm.root()};
    write_file(tmp, block.particles, block.particles.size(), metadata,
               std::span<const ParticleSet<Dim>>{}, sharing);
  } catch (const std::runtime_error& e) {
    failure = e.what();
  }
  if (comm.any(!failure.empty())) {
    std::error_code ignored;
    if (comm.root()) std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("snapshot " + path.string() + ": "
                             + (failure.empty() ? "another rank failed to write it" : failure));
  }
  if (comm.root()) {
    try {
      write_atomically(path, [](const std::filesystem::path&) {});  // the file is written
    } catch (const std::runtime_error& e) {
      failure = e.what();
    }
  }
  if (comm.any(!failure.empty()))
    throw std::runtime_error("snapshot " + path.string() + ": "
                             + (failure.empty() ? "the root failed to rename it" : failure));
}

bool collective_snapshots() {
  return collective_hdf5_available();
}

template void write_snapshot<1>(const std::filesystem::path&, const ParticleSet<1>&, std::size_t,
                                const SnapshotMetadata<1>&, std::span<const ParticleSet<1>>);
template void write_snapshot<2>(const std::filesystem::path&, const ParticleSet<2>&, std::size_t,
                                const SnapshotMetadata<2>&, std::span<const ParticleSet<2>>);
template void write_snapshot<3>(const std::filesystem::path&, const ParticleSet<3>&, std::size_t,
                                const SnapshotMetadata<3>&, std::span<const ParticleSet<3>>);

template void write_snapshot_together<1>(const std::filesystem::path&, const IdBlock<1>&,
                                         const SnapshotMetadata<1>&, const Communicator&);
template void write_snapshot_together<2>(const std::filesystem::path&, const IdBlock<2>&,
                                         const SnapshotMetadata<2>&, const Communicator&);
template void write_snapshot_together<3>(const std::filesystem::path&, const IdBlock<3>&,
                                         const SnapshotMetadata<3>&, const Communicator&);

}  // namespace shockbench::solver
