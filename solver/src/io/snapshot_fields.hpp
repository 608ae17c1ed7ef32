#pragma once
// The one table mapping every ParticleSet field to its /PartType0 dataset: name, description
// and SWIFT unit exponents. A static_assert ties it to ParticleSet::fields(), so a field added
// to the particle set without a dataset here (which would break bit-for-bit restarts) does not
// compile.

#include <cstdint>
#include <tuple>
#include <utility>

#include <hdf5.h>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver::snapshot_detail {

// Exponents of mass, length and time in the field's dimension (SWIFT's "U_M exponent", ...).
struct UnitExponents {
  float mass = 0, length = 0, time = 0;
};

template <typename Member>
struct FieldSpec {
  Member member;
  const char* name;
  const char* description;
  UnitExponents units;
};
template <typename Member>
FieldSpec(Member, const char*, const char*, UnitExponents) -> FieldSpec<Member>;

// Same order as ParticleSet::fields(). Densities are per Dim-volume, so exponents depend on Dim.
template <int Dim>
constexpr auto snapshot_fields() {
  using P = ParticleSet<Dim>;
  constexpr float d = Dim;
  return std::make_tuple(
      FieldSpec{&P::x, "Coordinates", "Positions of the particles", {0, 1, 0}},
      FieldSpec{&P::v, "Velocities", "Velocities of the particles", {0, 1, -1}},
      FieldSpec{
          &P::a, "Accelerations", "Accelerations dv/dt at the last force evaluation", {0, 1, -2}},
      FieldSpec{&P::m, "Masses", "Masses of the particles", {1, 0, 0}},
      FieldSpec{&P::rho, "Densities", "Summation densities of the particles", {1, -d, 0}},
      FieldSpec{&P::u, "InternalEnergies", "Specific internal energies", {0, 2, -2}},
      FieldSpec{&P::dudt, "InternalEnergyRates", "du/dt at the last force evaluation", {0, 2, -3}},
      FieldSpec{&P::p, "Pressures", "Pressures from the equation of state", {1, 2 - d, -2}},
      FieldSpec{&P::cs, "SoundSpeeds", "Sound speeds", {0, 1, -1}},
      FieldSpec{&P::h, "SmoothingLengths", "Smoothing lengths (kernel scale h)", {0, 1, 0}},
      FieldSpec{&P::omega, "Omega", "Grad-h correction terms Omega", {0, 0, 0}},
      FieldSpec{
          &P::alpha, "ViscosityParameters", "Artificial viscosity parameters alpha", {0, 0, 0}},
      FieldSpec{&P::dalpha_dt, "ViscosityRates", "d(alpha)/dt at the last evaluation", {0, 0, -1}},
      FieldSpec{&P::div_v, "VelocityDivergences", "SPH estimates of div v", {0, 0, -1}},
      FieldSpec{&P::curl_v, "VelocityCurls", "SPH estimates of |curl v|", {0, 0, -1}},
      FieldSpec{&P::ddiv_v_dt, "VelocityDivergenceRates", "d(div v)/dt estimates", {0, 0, -2}},
      FieldSpec{&P::id, "ParticleIDs", "Unique particle identifiers", {0, 0, 0}},
      FieldSpec{&P::level, "Levels", "Smoothing-length levels of Regularized SPH", {0, 0, 0}});
}

template <int Dim>
constexpr bool matches_particle_set() {
  constexpr auto table = snapshot_fields<Dim>();
  constexpr auto fields = ParticleSet<Dim>::fields();
  constexpr std::size_t n = std::tuple_size_v<decltype(fields)>;
  if (std::tuple_size_v<decltype(table)> != n) return false;
  return []<std::size_t... I>(std::index_sequence<I...>, const auto& t, const auto& f) {
    return ((std::get<I>(t).member == std::get<I>(f)) && ...);
  }
  (std::make_index_sequence<n>{}, table, fields);
}
static_assert(matches_particle_set<1>() && matches_particle_set<2>() && matches_particle_set<3>(),
              "every ParticleSet field needs a snapshot dataset, in fields() order");

// On-disk and in-memory HDF5 types of a field's element (vectors are rows of doubles).
template <typename T>
struct Hdf5Type;
template <>
struct Hdf5Type<double> {
  static hid_t file() { return H5T_IEEE_F64LE; }
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
};
template <>
struct Hdf5Type<std::int64_t> {
  static hid_t file() { return H5T_STD_I64LE; }
  static hid_t memory() { return H5T_NATIVE_INT64; }
};
template <>
struct Hdf5Type<std::uint8_t> {
  static hid_t file() { return H5T_STD_U8LE; }
  static hid_t memory() { return H5T_NATIVE_UINT8; }
};

// Columns of a vector dataset: always 3 (SWIFT's layout), zero-padded in 1D and 2D.
inline constexpr hsize_t vector_columns = 3;

// Names of the root groups the snapshot writer owns (extra groups must avoid them).
inline constexpr const char* reserved_groups[] = {
    "Header",      "Units",         "InternalCodeUnits", "Cosmology",   "Policy",
    "RuntimePars", "SubgridScheme", "Parameters",        "HydroScheme", "Code",
    "RunState",    "PartType0",     "Reference"};

// Root groups /OutflowDeparted0, 1, ...: the outflows' departed particles (Snapshot::departed),
// with PartType0's datasets. Extra groups must not start with it either.
inline constexpr const char* departed_group = "OutflowDeparted";

}  // namespace shockbench::solver::snapshot_detail
