#pragma once
// One reader per snapshot layout (snapshot_formats.hpp); each fills what its file holds and
// leaves the rest to complete_fields.

#include <filesystem>

#include <shockbench/verification/snapshots/particle_table.hpp>

namespace shockbench::verification {

ParticleTable read_swift(const std::filesystem::path& file, int dim);
ParticleTable read_phantom(const std::filesystem::path& file, int dim);
ParticleTable read_shockbench(const std::filesystem::path& file);
ParticleTable read_columns(const std::filesystem::path& file);

}  // namespace shockbench::verification
