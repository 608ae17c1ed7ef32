// The /Reference group of a snapshot: exact solution at the particles and its jumps.

#include <set>
#include <stdexcept>

#include "io/hdf5_util.hpp"

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/solver/io/snapshot_reference.hpp>

namespace shockbench::solver {
namespace {

using hdf5::Location;

void validate(std::span<const ReferenceColumn> columns, const JumpTable& table) {
  std::set<std::string> seen;
  for (const auto& c : columns) {
    if (c.name.empty() || c.name.find('/') != std::string::npos || c.name == "Jumps"
        || c.name == ".")
      throw std::invalid_argument("write_reference: column name '" + c.name
                                  + "' must be non-empty, contain no '/' and not be 'Jumps'");
    if (!seen.insert(c.name).second)
      throw std::invalid_argument("write_reference: column '" + c.name + "' appears twice");
  }
  const std::size_t s = table.state_names.size();
  for (std::size_t j = 0; j < table.jumps.size(); ++j)
    if (table.jumps[j].left.size() != s || table.jumps[j].right.size() != s)
      throw std::invalid_argument("write_reference: jump " + std::to_string(j)
                                  + " must have left and right states of " + std::to_string(s)
                                  + " values (state_names)");
}

std::size_t particle_count(const Location& root) {
  hdf5::Handle g = hdf5::open_group(root, "Header");
  const auto count = hdf5::read_int64_array(Location{g.get(), "/Header"}, "NumPart_ThisFile");
  if (count.empty() || count[0] < 0)
    throw std::runtime_error("attribute /Header:NumPart_ThisFile has no valid gas count");
  return static_cast<std::size_t>(count[0]);
}

// Row-major J x S matrix of the left or right states.
std::vector<double> states(const JumpTable& table, bool left) {
  std::vector<double> out;
  for (const auto& j : table.jumps) {
    const auto& s = left ? j.left : j.right;
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

void write_group(const std::filesystem::path& file_path, std::span<const ReferenceColumn> columns,
                 const JumpTable& table) {
  hdf5::Handle file = hdf5::open_file(file_path, true);
  hdf5::Handle root_group = hdf5::group(H5Gopen2(file.get(), "/", H5P_DEFAULT), "opening /");
  const Location root{root_group.get(), "/"};
  const std::size_t n = particle_count(root);
  for (const auto& c : columns)
    if (c.values.size() != n)
      throw std::invalid_argument("write_reference: column '" + c.name + "' has "
                                  + std::to_string(c.values.size()) + " values, the snapshot "
                                  + std::to_string(n) + " particles");
  if (hdf5::has_link(root, "Reference"))
    hdf5::check(H5Ldelete(root.id, "Reference", H5P_DEFAULT), "replacing /Reference");
  {
    hdf5::Handle g = hdf5::create_group(root, "Reference");
    const Location ref{g.get(), "/Reference"};
    for (const auto& c : columns)
      hdf5::write_dataset(ref, c.name, c.values.data(), n, 0, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
    hdf5::Handle jg = hdf5::create_group(ref, "Jumps");
    const Location jumps{jg.get(), "/Reference/Jumps"};
    hdf5::write_array_attribute(jumps, "StateNames",
                                std::span<const std::string>(table.state_names));
    std::vector<double> position;
    std::vector<std::string> kind;
    for (const auto& j : table.jumps) {
      position.push_back(j.position);
      kind.push_back(j.kind);
    }
    const hsize_t count = table.jumps.size();
    hdf5::write_dataset(jumps, "Position", position.data(), count, 0, H5T_IEEE_F64LE,
                        H5T_NATIVE_DOUBLE);
    hdf5::write_string_dataset(jumps, "Kind", kind);
    // With no state components there is no J x 0 matrix to store (and none is read back).
    if (!table.state_names.empty()) {
      const hsize_t s = table.state_names.size();
      const auto left = states(table, true), right = states(table, false);
      hdf5::write_dataset(jumps, "LeftStates", left.data(), count, s, H5T_IEEE_F64LE,
                          H5T_NATIVE_DOUBLE);
      hdf5::write_dataset(jumps, "RightStates", right.data(), count, s, H5T_IEEE_F64LE,
                          H5T_NATIVE_DOUBLE);
    }
  }
  root_group.close("/");
  file.close("the file");
}

}  // namespace

void write_reference(const std::filesystem::path& path, std::span<const ReferenceColumn> columns,
                     const JumpTable& jumps) {
  validate(columns, jumps);
  const hdf5::ErrorPrintingOff quiet;
  try {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error("file not found");
    write_atomically(path, [&](const std::filesystem::path& tmp) {
      std::filesystem::copy_file(path, tmp, std::filesystem::copy_options::overwrite_existing);
      write_group(tmp, columns, jumps);
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("snapshot " + path.string() + ": " + e.what());
  }
}

ReferenceData read_reference(const std::filesystem::path& path) {
  const hdf5::ErrorPrintingOff quiet;
  try {
    hdf5::Handle file = hdf5::open_file(path, false);
    hdf5::Handle root_group = hdf5::group(H5Gopen2(file.get(), "/", H5P_DEFAULT), "opening /");
    const Location root{root_group.get(), "/"};
    const std::size_t n = particle_count(root);
    hdf5::Handle g = hdf5::open_group(root, "Reference");
    const Location ref{g.get(), "/Reference"};
    ReferenceData data;
    for (const auto& name : hdf5::link_names(ref)) {
      if (name == "Jumps") continue;
      ReferenceColumn column{name, std::vector<double>(n)};
      hdf5::read_dataset(ref, name, column.values.data(), n, 0, H5T_NATIVE_DOUBLE);
      data.columns.push_back(std::move(column));
    }
    hdf5::Handle jg = hdf5::open_group(ref, "Jumps");
    const Location jumps{jg.get(), "/Reference/Jumps"};
    data.jumps.state_names = hdf5::read_string_array(jumps, "StateNames");
    const std::vector<std::string> kind = hdf5::read_string_dataset(jumps, "Kind");
    const std::size_t count = kind.size(), s = data.jumps.state_names.size();
    std::vector<double> position(count), left(count * s), right(count * s);
    hdf5::read_dataset(jumps, "Position", position.data(), count, 0, H5T_NATIVE_DOUBLE);
    if (s > 0) {
      hdf5::read_dataset(jumps, "LeftStates", left.data(), count, s, H5T_NATIVE_DOUBLE);
      hdf5::read_dataset(jumps, "RightStates", right.data(), count, s, H5T_NATIVE_DOUBLE);
    }
    for (std::size_t j = 0; j < count; ++j) {
      const auto row = static_cast<std::ptrdiff_t>(j * s),
                 end = row + static_cast<std::ptrdiff_t>(s);
      data.jumps.jumps.push_back({position[j], kind[j],
                                  std::vector<double>(left.begin() + row, left.begin() + end),
                                  std::vector<double>(right.begin() + row, right.begin() + end)});
    }
    return data;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("snapshot " + path.string() + ": " + e.what());
  }
}

}  // namespace shockbench::solver
