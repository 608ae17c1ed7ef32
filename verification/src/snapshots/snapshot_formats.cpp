#include <system_error>

#include "snapshots/format_readers.hpp"
#include "snapshots/hdf5_file.hpp"

#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/snapshots/snapshot_formats.hpp>

namespace shockbench::verification {

std::string_view to_string(SnapshotFormat format) {
  switch (format) {
    case SnapshotFormat::swift:
      return "swift";
    case SnapshotFormat::phantom:
      return "phantom";
    case SnapshotFormat::shockbench:
      return "shockbench";
    case SnapshotFormat::columns:
      break;
  }
  return "columns";
}

std::optional<SnapshotFormat> parse_snapshot_format(std::string_view text) {
  if (text == "auto") return std::nullopt;
  for (SnapshotFormat f : {SnapshotFormat::swift, SnapshotFormat::phantom,
                           SnapshotFormat::shockbench, SnapshotFormat::columns}) {
    if (text == to_string(f)) return f;
  }
  throw ParameterError("--format: '" + std::string(text)
                       + "' is not allowed (allowed: auto, swift, phantom, shockbench, columns)");
}

SnapshotFormat detect_snapshot_format(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw ParameterError(file.string() + ": no such file");
  if (std::filesystem::is_directory(file, ec))
    throw ParameterError(file.string() + ": is a folder, not a snapshot file");
  if (!h5::is_hdf5(file)) return SnapshotFormat::columns;
  const h5::File f(file);
  if (f.attribute_text("/Header", "Code") == "ShockBench" && f.has("/PartType0"))
    return SnapshotFormat::shockbench;
  if (f.has("/PartType0")) return SnapshotFormat::swift;
  if (f.has("/header") && f.has("/particles")) return SnapshotFormat::phantom;
  std::string holds;
  for (const auto& c : f.children("/")) holds += (holds.empty() ? "" : ", ") + c;
  throw ParameterError(file.string() + ": unknown HDF5 layout: neither /PartType0 (SWIFT, "
                       "ShockBench) nor /header with /particles (Phantom); it holds "
                       + (holds.empty() ? std::string("nothing") : holds));
}

ParticleTable read_particle_table(const std::filesystem::path& file,
                                  std::optional<SnapshotFormat> format, int dim) {
  const SnapshotFormat f = format ? *format : detect_snapshot_format(file);
  switch (f) {
    case SnapshotFormat::swift:
      return read_swift(file, dim);
    case SnapshotFormat::phantom:
      return read_phantom(file, dim);
    case SnapshotFormat::shockbench:
      return read_shockbench(file);
    case SnapshotFormat::columns:
      break;
  }
  if (format && h5::is_hdf5(file))
    throw ParameterError(file.string() + ": --format columns, but the file is HDF5");
  return read_columns(file);
}

}  // namespace shockbench::verification
