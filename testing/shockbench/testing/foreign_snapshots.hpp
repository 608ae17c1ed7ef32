#pragma once
// Test-only writers of other codes' snapshot layouts, following their documented output (names,
// types, shapes, attribute or dataset), independent of ShockBench's own snapshot writer:
//   SWIFT (src/common_io.c, src/hydro/*/hydro_io.h): /Header, /Units and /HydroScheme
//     attributes, each a one-element array (strings scalar, fixed length); /PartType0 with
//     Coordinates (N x 3 double), Velocities (N x 3 float), Masses, SmoothingLengths,
//     InternalEnergies, Densities, Pressures (float) and ParticleIDs (unsigned 64-bit), chunked.
//     Initial conditions as SWIFT's example makeIC scripts write them: Time 0, no HydroScheme,
//     the singular names SmoothingLength, InternalEnergy (and Density if given), no pressure.
//   Phantom, as phantom2hdf5 writes it (src/main/utils_dumpfiles_hdf5.f90, utils_hdf5.f90):
//     /header scalar datasets (double reals, int32 integers) with massoftype and npartoftype
//     arrays; /particles itype (int8), xyz and vxyz (N x 3 double), h (float), u (double),
//     iorig (int64), gzip-compressed in chunks; an empty /sinks group.
// Options leave a field out or give it a wrong shape, to make bad files.

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <hdf5.h>

namespace shockbench::testing {

struct ForeignParticles {
  std::vector<std::array<double, 3>> x, v;
  std::vector<double> m, rho, p, u, h;
};

struct SwiftOptions {
  int dim = 1;
  double time = 0.2;
  float gamma = 1.4f;
  float kernel_gamma = 1.825742f;
  float eta = 1.2348f;
  bool initial_conditions = false;  // makeIC layout: singular names, Time 0, no HydroScheme
  bool double_velocities = false;
  std::array<double, 3> box = {1.0, 1.0, 1.0};
  double unit_length = 1.0, unit_mass = 1.0, unit_time = 1.0;
  bool units_group = true;  // false: no /Units at all
  std::string leave_out;    // a PartType0 dataset not to write
  bool coordinates_two_columns = false;
  unsigned long long total_particles = 0;  // NumPart_Total if > N: one file of several
};

struct PhantomOptions {
  double time = 0.05;
  double gamma = 1.4;
  double hfact = 1.2;
  double massoftype_gas = 1.0;
  std::vector<std::int8_t> itype;  // empty: every particle gas (1)
  double udist = 1.0, umass = 1.0, utime = 1.0;
  std::string leave_out;  // a /particles or /header dataset not to write
};

namespace foreign_detail {

class Id {
 public:
  Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {
    if (id < 0) throw std::runtime_error("HDF5 call failed while writing a test fixture");
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { closer_(id_); }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

inline void check(herr_t status) {
  if (status < 0) throw std::runtime_error("HDF5 call failed while writing a test fixture");
}

// SWIFT's io_write_attribute: a simple dataspace of `count` elements.
inline void attribute(hid_t loc, const char* name, hid_t type, const void* data, hsize_t count) {
  Id space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  Id attr(H5Acreate2(loc, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(H5Awrite(attr.get(), type, data));
}

// SWIFT's io_write_attribute_s: a scalar fixed-length string of the string's length.
inline void text_attribute(hid_t loc, const char* name, const std::string& text) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), text.empty() ? 1 : text.size()));
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(H5Awrite(attr.get(), type.get(), text.c_str()));
}

// A dataset of rows x cols (cols 0: one-dimensional) stored as `file_type`, optionally chunked
// and gzip-compressed; `data` is in `mem_type`.
inline void dataset(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, const void* data,
                    hsize_t rows, hsize_t cols, bool chunked, bool gzip) {
  const hsize_t dims[2] = {rows, cols};
  const int rank = cols == 0 ? 1 : 2;
  Id space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  Id plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (chunked && rows > 0) {
    check(H5Pset_chunk(plist.get(), rank, dims));
    if (gzip) check(H5Pset_deflate(plist.get(), 9));
  }
  Id set(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
         H5Dclose);
  if (rows > 0) check(H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data));
}

// Phantom's write_to_hdf5 of a scalar: a scalar dataspace.
inline void scalar_dataset(hid_t loc, const char* name, hid_t type, const void* data) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id set(H5Dcreate2(loc, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data));
}

inline std::vector<double> flat(const std::vector<std::array<double, 3>>& v) {
  std::vector<double> out;
  for (const auto& a : v) out.insert(out.end(), a.begin(), a.end());
  return out;
}

inline std::vector<float> floats(const std::vector<double>& v) {
  return std::vector<float>(v.begin(), v.end());
}

}  // namespace foreign_detail

inline void write_swift_layout(const std::filesystem::path& path, const ForeignParticles& p,
                               const SwiftOptions& o = {}) {
  using namespace foreign_detail;
  const hsize_t n = p.x.size();
  Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  {
    Id header(H5Gcreate2(file.get(), "/Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    attribute(header.get(), "BoxSize", H5T_NATIVE_DOUBLE, o.box.data(), 3);
    const double time = o.initial_conditions ? 0.0 : o.time;
    attribute(header.get(), "Time", H5T_NATIVE_DOUBLE, &time, 1);
    const int dim = o.dim;
    attribute(header.get(), "Dimension", H5T_NATIVE_INT, &dim, 1);
    const long long this_file[7] = {static_cast<long long>(n), 0, 0, 0, 0, 0, 0};
    attribute(header.get(), "NumPart_ThisFile", H5T_NATIVE_LLONG, this_file, 7);
    const unsigned total[7] = {
        static_cast<unsigned>(o.total_particles > n ? o.total_particles : n), 0, 0, 0, 0, 0, 0};
    const unsigned high[7] = {0, 0, 0, 0, 0, 0, 0};
    attribute(header.get(), "NumPart_Total", H5T_NATIVE_UINT, total, 7);
    attribute(header.get(), "NumPart_Total_HighWord", H5T_NATIVE_UINT, high, 7);
    const double mass_table[7] = {0, 0, 0, 0, 0, 0, 0};
    attribute(header.get(), "MassTable", H5T_NATIVE_DOUBLE, mass_table, 7);
    const int one = 1, zero = 0;
    attribute(header.get(), "NumFilesPerSnapshot", H5T_NATIVE_INT, &one, 1);
    if (o.initial_conditions) {
      attribute(header.get(), "Flag_Entropy_ICs", H5T_NATIVE_INT, &zero, 1);
    } else {
      const double redshift = 0.0, scale = 1.0;
      attribute(header.get(), "Redshift", H5T_NATIVE_DOUBLE, &redshift, 1);
      attribute(header.get(), "Scale-factor", H5T_NATIVE_DOUBLE, &scale, 1);
      text_attribute(header.get(), "Code", "SWIFT");
      text_attribute(header.get(), "RunName", "fixture");
    }
  }
  if (o.units_group) {
    Id units(H5Gcreate2(file.get(), "/Units", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    const double one = 1.0;
    attribute(units.get(), "Unit mass in cgs (U_M)", H5T_NATIVE_DOUBLE, &o.unit_mass, 1);
    attribute(units.get(), "Unit length in cgs (U_L)", H5T_NATIVE_DOUBLE, &o.unit_length, 1);
    attribute(units.get(), "Unit time in cgs (U_t)", H5T_NATIVE_DOUBLE, &o.unit_time, 1);
    attribute(units.get(), "Unit current in cgs (U_I)", H5T_NATIVE_DOUBLE, &one, 1);
    attribute(units.get(), "Unit temperature in cgs (U_T)", H5T_NATIVE_DOUBLE, &one, 1);
  }
  if (!o.initial_conditions) {
    Id hydro(H5Gcreate2(file.get(), "/HydroScheme", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Gclose);
    attribute(hydro.get(), "Adiabatic index", H5T_NATIVE_FLOAT, &o.gamma, 1);
    const int dim = o.dim;
    attribute(hydro.get(), "Dimension", H5T_NATIVE_INT, &dim, 1);
    text_attribute(hydro.get(), "Scheme", "SPHENIX (Borrow+ 2020)");
    text_attribute(hydro.get(), "Kernel function", "Cubic spline (M4)");
    attribute(hydro.get(), "Kernel eta", H5T_NATIVE_FLOAT, &o.eta, 1);
    attribute(hydro.get(), "Kernel gamma", H5T_NATIVE_FLOAT, &o.kernel_gamma, 1);
  }
  Id part(H5Gcreate2(file.get(), "/PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  auto wanted = [&](const char* name) { return o.leave_out != name; };
  const bool ic = o.initial_conditions;
  if (wanted("Coordinates")) {
    std::vector<double> x = flat(p.x);
    if (o.coordinates_two_columns) {
      std::vector<double> two;
      for (const auto& a : p.x) two.insert(two.end(), {a[0], a[1]});
      dataset(part.get(), "Coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, two.data(), n, 2, true,
              false);
    } else {
      dataset(part.get(), "Coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, x.data(), n, 3, true,
              false);
    }
  }
  if (wanted("Velocities")) {
    const std::vector<double> v = flat(p.v);
    if (o.double_velocities || ic) {
      dataset(part.get(), "Velocities", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), n, 3, true,
              false);
    } else {
      const std::vector<float> vf = floats(v);
      dataset(part.get(), "Velocities", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, vf.data(), n, 3, true,
              false);
    }
  }
  auto scalar_field = [&](const char* name, const std::vector<double>& values) {
    if (!wanted(name) || values.empty()) return;
    if (ic) {
      dataset(part.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), n, 0, false,
              false);
    } else {
      const std::vector<float> f = floats(values);
      dataset(part.get(), name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, f.data(), n, 0, true, false);
    }
  };
  scalar_field("Masses", p.m);
  scalar_field(ic ? "SmoothingLength" : "SmoothingLengths", p.h);
  scalar_field(ic ? "InternalEnergy" : "InternalEnergies", p.u);
  scalar_field(ic ? "Density" : "Densities", p.rho);
  if (!ic) scalar_field("Pressures", p.p);
  if (wanted("ParticleIDs")) {
    std::vector<unsigned long long> ids(n);
    for (hsize_t i = 0; i < n; ++i) ids[i] = i + 1;
    dataset(part.get(), "ParticleIDs", H5T_STD_U64LE, H5T_NATIVE_ULLONG, ids.data(), n, 0, !ic,
            false);
  }
}

inline void write_phantom_layout(const std::filesystem::path& path, const ForeignParticles& p,
                                 const PhantomOptions& o = {}) {
  using namespace foreign_detail;
  const hsize_t n = p.x.size();
  constexpr int kTypes = 8;
  Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  {
    Id header(H5Gcreate2(file.get(), "/header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    auto real = [&](const char* name, double v) {
      if (o.leave_out != name) scalar_dataset(header.get(), name, H5T_NATIVE_DOUBLE, &v);
    };
    auto integer = [&](const char* name, int v) {
      scalar_dataset(header.get(), name, H5T_NATIVE_INT, &v);
    };
    {
      const std::string ident = "FT:Phantom fixture";
      Id type(H5Tcopy(H5T_C_S1), H5Tclose);
      check(H5Tset_size(type.get(), ident.size()));
      scalar_dataset(header.get(), "fileident", type.get(), ident.c_str());
    }
    integer("ntypes", kTypes);
    integer("isink", 0);
    integer("nptmass", 0);
    integer("nparttot", static_cast<int>(n));
    int counts[kTypes] = {};
    for (hsize_t i = 0; i < n; ++i) {
      const int t = o.itype.empty() ? 1 : std::abs(o.itype[i]);
      if (t >= 1 && t <= kTypes) ++counts[t - 1];
    }
    dataset(header.get(), "npartoftype", H5T_NATIVE_INT, H5T_NATIVE_INT, counts, kTypes, 0, false,
            false);
    integer("ieos", 2);
    real("time", o.time);
    real("gamma", o.gamma);
    real("hfact", o.hfact);
    real("rhozero", 1.0);
    real("C_cour", 0.3);
    real("alpha", 1.0);
    double masses[kTypes] = {};
    masses[0] = o.massoftype_gas;
    for (int k = 1; k < kTypes; ++k) masses[k] = 0.5;
    if (o.leave_out != "massoftype")
      dataset(header.get(), "massoftype", H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, masses, kTypes, 0,
              false, false);
    for (const char* bound : {"xmin", "ymin", "zmin"}) real(bound, -0.5);
    for (const char* bound : {"xmax", "ymax", "zmax"}) real(bound, 0.5);
    real("udist", o.udist);
    real("umass", o.umass);
    real("utime", o.utime);
  }
  Id part(H5Gcreate2(file.get(), "/particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  auto wanted = [&](const char* name) { return o.leave_out != name; };
  if (wanted("itype")) {
    std::vector<std::int8_t> itype = o.itype.empty() ? std::vector<std::int8_t>(n, 1) : o.itype;
    dataset(part.get(), "itype", H5T_NATIVE_INT8, H5T_NATIVE_INT8, itype.data(), n, 0, true, true);
  }
  if (wanted("xyz")) {
    const std::vector<double> x = flat(p.x);
    dataset(part.get(), "xyz", H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, x.data(), n, 3, true, true);
  }
  if (wanted("h")) {
    const std::vector<float> h = floats(p.h);
    dataset(part.get(), "h", H5T_NATIVE_FLOAT, H5T_NATIVE_FLOAT, h.data(), n, 0, true, true);
  }
  if (wanted("vxyz")) {
    const std::vector<double> v = flat(p.v);
    dataset(part.get(), "vxyz", H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, v.data(), n, 3, true, true);
  }
  if (wanted("u"))
    dataset(part.get(), "u", H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, p.u.data(), n, 0, true, true);
  std::vector<long long> iorig(n);
  for (hsize_t i = 0; i < n; ++i) iorig[i] = static_cast<long long>(i + 1);
  dataset(part.get(), "iorig", H5T_NATIVE_LLONG, H5T_NATIVE_LLONG, iorig.data(), n, 0, true, true);
  Id sinks(H5Gcreate2(file.get(), "/sinks", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
}

}  // namespace shockbench::testing
