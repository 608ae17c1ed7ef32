// Phantom's HDF5 dumps as phantom2hdf5 writes them (Phantom's src/main/utils_dumpfiles_hdf5.f90):
// /header holds scalar datasets (time, gamma, hfact, udist, umass, utime) and the per-type arrays
// massoftype and npartoftype; /particles holds xyz and vxyz (N x 3), h (float), u, and itype
// (the type, negative while a particle is inactive). Density is not stored: rho = m (hfact/h)^3;
// h < 0 marks a dead (accreted) particle. Only gas (type 1) is judged.

#include <cmath>
#include <string>

#include "snapshots/format_readers.hpp"
#include "snapshots/hdf5_file.hpp"

#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

ParticleTable read_phantom(const std::filesystem::path& file, int dim) {
  const h5::File f(file);
  const std::string name = file.string();
  if (dim != 0 && dim != 3)
    throw ParameterError(name + ": Phantom dumps are 3D, not --dim " + std::to_string(dim));
  ParticleTable t;
  t.file = file;
  t.format = SnapshotFormat::phantom;
  t.dim = 3;
  t.variant = "phantom";
  auto need = [&](const char* dataset) {
    const auto v = f.scalar(std::string("/header/") + dataset);
    if (!v) throw ParameterError(name + ": dataset /header/" + dataset + " is missing");
    return *v;
  };
  t.time = need("time");
  t.gamma = need("gamma");
  t.gamma_source = "/header/gamma";
  t.eta = need("hfact");
  t.eta_source = "/header/hfact";
  const auto massoftype = f.vector("/header/massoftype");
  if (!massoftype || massoftype->empty())
    throw ParameterError(name + ": dataset /header/massoftype is missing");
  const std::vector<hsize_t> coords = f.shape("/particles/xyz");
  if (coords.size() != 2 || coords[1] != 3)
    throw ParameterError(name + ": dataset /particles/xyz has shape " + h5::shape_text(coords)
                         + ", expected N x 3");
  const hsize_t n = coords[0];
  const std::vector<double> xyz = f.numbers("/particles/xyz", {n, 3});
  const std::vector<double> vxyz = f.numbers("/particles/vxyz", {n, 3});
  const std::vector<double> h = f.numbers("/particles/h", {n});
  if (!f.has("/particles/u"))
    throw ParameterError(name + ": dataset /particles/u is missing (an isothermal dump: judge needs "
                                "the internal energy of adiabatic gas)");
  const std::vector<double> u = f.numbers("/particles/u", {n});
  std::vector<double> itype(n, 1.0), pressure;
  if (f.has("/particles/itype")) itype = f.numbers("/particles/itype", {n});
  if (f.has("/particles/pressure")) pressure = f.numbers("/particles/pressure", {n});
  std::size_t dead = 0, other = 0;
  for (hsize_t i = 0; i < n; ++i) {
    const double type = std::abs(itype[i]);
    if (type != 1.0) {
      ++other;
      continue;
    }
    if (!(h[i] > 0)) {
      ++dead;
      continue;
    }
    t.x.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
    t.v.push_back({vxyz[3 * i], vxyz[3 * i + 1], vxyz[3 * i + 2]});
    t.m.push_back((*massoftype)[0]);
    t.h.push_back(h[i]);
    t.u.push_back(u[i]);
    if (!pressure.empty()) t.p.push_back(pressure[i]);
  }
  if (dead > 0) t.notes.push_back(std::to_string(dead) + " dead particles (h <= 0) left out");
  if (other > 0)
    t.notes.push_back(std::to_string(other) + " particles of other types than gas left out");
  std::string units;
  bool identity = true;
  for (const char* key : {"udist", "umass", "utime"}) {
    const auto v = f.scalar(std::string("/header/") + key);
    if (!v || *v != 1.0) identity = false;
    units += (units.empty() ? "" : ", ") + std::string(key) + " = "
             + (v ? short_text(*v) : std::string("?"));
  }
  if (!identity)
    t.units = "code units of the file assumed (" + units
              + "): the case's values are read in those units, nothing is converted";
  return t;
}

}  // namespace shockbench::verification
