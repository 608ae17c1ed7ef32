// SWIFT's snapshots and initial conditions (SWIFT's src/common_io.c, the Header and Units it
// writes, and src/hydro/*/hydro_io.h, the PartType0 fields): coordinates always have three
// columns and Header/Dimension says how many count; velocities and scalars may be float or
// double; initial conditions use singular names and carry no time, no HydroScheme and no density.

#include <cmath>
#include <string>
#include <vector>

#include "snapshots/format_readers.hpp"
#include "snapshots/hdf5_file.hpp"

#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {
namespace {

// SWIFT's kernel_gamma (support over h) of its default cubic spline, by dimension
// (src/kernel_hydro.h), for initial conditions, which do not record it.
constexpr double kCubicKernelGamma[4] = {0.0, 1.732051, 1.778002, 1.825742};

// The first of the names that exists under /PartType0, or "" (snapshot name, then the initial
// conditions' one).
std::string first_of(const h5::File& f, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const std::string path = std::string("/PartType0/") + n;
    if (f.has(path)) return path;
  }
  return "";
}

std::vector<std::array<double, 3>> triples(const std::vector<double>& flat) {
  std::vector<std::array<double, 3>> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

// What judge assumes of the file's units when they are not 1 (or are not given): a missing
// attribute counts as not 1, since the file leaves its unit unknown.
std::string assumed_units(const h5::File& f) {
  if (!f.has("/Units"))
    return "code units assumed: no /Units group, so the case's values are taken in the file's "
           "units";
  std::string units;
  bool identity = true;
  for (const auto& [name, symbol] :
       {std::pair<const char*, const char*>{"Unit length in cgs (U_L)", "U_L"},
        {"Unit mass in cgs (U_M)", "U_M"},
        {"Unit time in cgs (U_t)", "U_t"}}) {
    const auto v = f.attribute_number("/Units", name);
    if (!v || *v != 1.0) identity = false;
    units += (units.empty() ? "" : ", ") + std::string(symbol) + " = "
             + (v ? short_text(*v) : std::string("?"));
  }
  if (identity) return "";
  return "code units of the file assumed (/Units " + units
         + "): the case's values are read in those units, nothing is converted";
}

}  // namespace

ParticleTable read_swift(const std::filesystem::path& file, int dim) {
  const h5::File f(file);
  ParticleTable t;
  t.file = file;
  t.format = SnapshotFormat::swift;
  if (!f.has("/PartType0")) throw ParameterError(file.string() + ": no /PartType0 group (gas)");
  const auto file_dim = f.attribute_number("/Header", "Dimension");
  if (file_dim) {
    if (*file_dim != 1 && *file_dim != 2 && *file_dim != 3)
      throw ParameterError(file.string() + ": /Header Dimension is " + short_text(*file_dim)
                           + ", not 1, 2 or 3");
    t.dim = int(*file_dim);
  } else if (dim != 0) {
    t.dim = dim;
    t.notes.push_back("no /Header Dimension: --dim " + std::to_string(dim) + " taken");
  } else {
    throw ParameterError(file.string() + ": /Header has no Dimension attribute (give --dim)");
  }
  const std::vector<hsize_t> coords = f.shape("/PartType0/Coordinates");
  if (coords.size() != 2 || coords[1] != 3)
    throw ParameterError(file.string() + ": dataset /PartType0/Coordinates has shape "
                         + h5::shape_text(coords) + ", expected N x 3");
  const hsize_t n = coords[0];
  // A snapshot written over several files holds part of the gas in each: judged alone, a part
  // would pass for the whole.
  if (f.has_attribute("/Header", "NumPart_ThisFile")
      && f.has_attribute("/Header", "NumPart_Total")) {
    const double here = f.attribute_numbers("/Header", "NumPart_ThisFile").front();
    double total = f.attribute_numbers("/Header", "NumPart_Total").front();
    if (f.has_attribute("/Header", "NumPart_Total_HighWord"))
      total += 4294967296.0 * f.attribute_numbers("/Header", "NumPart_Total_HighWord").front();
    if (here < total)
      throw ParameterError(file.string() + ": holds " + short_text(here) + " of the "
                           + short_text(total)
                           + " gas particles of a snapshot split over files (/Header "
                             "NumPart_ThisFile < NumPart_Total); judge reads whole snapshots");
  }
  t.x = triples(f.numbers("/PartType0/Coordinates", {n, 3}));
  t.v = triples(f.numbers("/PartType0/Velocities", {n, 3}));
  t.m = f.numbers("/PartType0/Masses", {n});
  const std::string h = first_of(f, {"SmoothingLengths", "SmoothingLength"});
  if (h.empty())
    throw ParameterError(file.string()
                         + ": dataset /PartType0/SmoothingLengths (or SmoothingLength) is missing");
  t.h = f.numbers(h, {n});
  auto optional_field = [&](std::vector<double>& field, const char* snapshot_name,
                            const char* initial_conditions_name) {
    const std::string path = first_of(f, {snapshot_name, initial_conditions_name});
    if (!path.empty()) field = f.numbers(path, {n});
  };
  optional_field(t.rho, "Densities", "Density");
  optional_field(t.p, "Pressures", "Pressure");
  optional_field(t.u, "InternalEnergies", "InternalEnergy");
  if (f.has("/PartType0/ParticleIDs")) (void)f.numbers("/PartType0/ParticleIDs", {n});
  t.time = f.attribute_number("/Header", "Time");
  if (f.has_attribute("/Header", "BoxSize")) t.box_size = f.attribute_numbers("/Header", "BoxSize");
  if (const auto g = f.attribute_number("/HydroScheme", "Adiabatic index")) {
    t.gamma = *g;
    t.gamma_source = "/HydroScheme Adiabatic index";
  }
  if (const auto eta = f.attribute_number("/HydroScheme", "Kernel eta")) {
    t.eta = *eta;
    t.eta_source = "/HydroScheme Kernel eta";
  }
  // SWIFT's h times Kernel gamma is the kernel's support, which ShockBench calls 2h.
  const auto kernel_gamma = f.attribute_number("/HydroScheme", "Kernel gamma");
  const double gamma_k = kernel_gamma ? *kernel_gamma : kCubicKernelGamma[t.dim];
  if (!(gamma_k > 0 && std::isfinite(gamma_k)))
    throw ParameterError(file.string() + ": /HydroScheme Kernel gamma is " + short_text(gamma_k)
                         + ", not > 0");
  t.h_scale = gamma_k / 2.0;
  t.notes.push_back("h = " + short_text(gamma_k) + " h_SWIFT / 2 (half the kernel support; "
                    + (kernel_gamma ? "/HydroScheme Kernel gamma" : "the cubic spline's, assumed")
                    + ")");
  t.units = assumed_units(f);
  t.variant = "swift";
  if (const auto scheme = f.attribute_text("/HydroScheme", "Scheme"); scheme && !scheme->empty())
    t.notes.push_back("scheme: " + *scheme);
  return t;
}

}  // namespace shockbench::verification
