#pragma once
// The particles of one snapshot file, whatever code wrote it, in one table: what `judge` reads
// from SWIFT, Phantom, ShockBench and text-column files (snapshot_formats.hpp), before the case
// says which gamma applies. Fields a file lacks are empty until complete_fields derives them.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::verification {

enum class SnapshotFormat { swift, phantom, shockbench, columns };

struct ParticleTable {
  std::filesystem::path file;
  SnapshotFormat format = SnapshotFormat::swift;
  int dim = 3;                              // coordinates that count (of the 3 stored)
  std::vector<std::array<double, 3>> x, v;  // unused directions are 0
  std::vector<double> m, rho, p, u, h;      // empty: not in the file
  std::optional<double> time;               // the file's time
  std::optional<double> gamma;              // the file's adiabatic index
  std::string gamma_source;                 // where in the file it was ("HydroScheme/...")
  std::optional<double> eta;                // h = eta (m / rho)^(1/d), to derive rho or h
  std::string eta_source;
  // ShockBench's h (support 2h for the cubic spline) is h_scale times the file's h; applied by
  // complete_fields after the derivations that use the file's own h.
  double h_scale = 1.0;
  std::vector<double> box_size;      // the box's edge lengths where the file says (SWIFT BoxSize)
  std::optional<double> resolution;  // the file's own resolution label (ShockBench snapshots)
  std::string variant;               // the code or scheme that wrote it
  std::size_t steps = 0;             // steps taken, where the file says
  std::vector<std::string> notes;    // what was assumed, converted or left out, for the summary
  // The cases' values have no units, so a file's are never converted: when they are not 1, or the
  // file does not say, this states that the file's code units were assumed and which they are
  // (empty: units of 1, or a layout without units).
  std::string units;

  std::size_t size() const { return x.size(); }
};

// Fills the fields the file lacked from those it has, then checks every value: rho = m (eta/h)^d
// without a density, h = eta (m/rho)^(1/d) without a smoothing length, p = (gamma - 1) rho u or
// u = p / ((gamma - 1) rho) without one of them; then h *= h_scale. `eta` (if > 0) replaces the
// file's. Throws ParameterError naming the file and the field when a field cannot be derived, or
// a value is NaN or infinite, or a mass, density or smoothing length is not positive.
void complete_fields(ParticleTable& table, double gamma, double eta = 0.0);

// The table as the solver's particle set (the first `Dim` coordinates), every value copied
// exactly; requires complete fields.
template <int Dim>
solver::ParticleSet<Dim> to_particle_set(const ParticleTable& table);

extern template solver::ParticleSet<1> to_particle_set<1>(const ParticleTable&);
extern template solver::ParticleSet<2> to_particle_set<2>(const ParticleTable&);
extern template solver::ParticleSet<3> to_particle_set<3>(const ParticleTable&);

}  // namespace shockbench::verification
