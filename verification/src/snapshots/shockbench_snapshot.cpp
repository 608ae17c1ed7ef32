// ShockBench's own snapshots, read by the solver's reader, which returns every field bit for bit:
// judged, they give the numbers of the run that wrote them.

#include <stdexcept>
#include <string>

#include "snapshots/format_readers.hpp"
#include "snapshots/hdf5_file.hpp"

#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/config/text_input.hpp>

namespace shockbench::verification {
namespace {

// A parameter of the run (/Parameters, "Section:key" -> text), as a number if it is one.
std::optional<double> parameter(const solver::AttributeList& list, const std::string& key) {
  for (const auto& [k, v] : list) {
    if (k != key) continue;
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* s = std::get_if<std::string>(&v)) {
      try {
        return parse_number(*s, key);
      } catch (const std::invalid_argument&) {
        return std::nullopt;
      }
    }
  }
  return std::nullopt;
}

template <int Dim>
void read_in(const std::filesystem::path& file, ParticleTable& t) {
  solver::Snapshot<Dim> s;
  try {
    s = solver::read_snapshot<Dim>(file);
  } catch (const std::runtime_error& e) {
    throw ParameterError(e.what());
  }
  const auto& ps = s.particles;
  const std::size_t n = ps.size();
  t.x.assign(n, {0.0, 0.0, 0.0});
  t.v.assign(n, {0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) {
      t.x[i][k] = ps.x[i][k];
      t.v[i][k] = ps.v[i][k];
    }
  }
  t.m = ps.m;
  t.rho = ps.rho;
  t.p = ps.p;
  t.u = ps.u;
  t.h = ps.h;
  t.time = s.metadata.time;
  t.steps = std::size_t(s.metadata.step);
  t.variant = s.metadata.scheme_name.empty() ? "shockbench" : s.metadata.scheme_name;
  t.resolution = parameter(s.metadata.parameters, "Run:resolution");
  if (const auto g = parameter(s.metadata.parameters, "InitialConditions:gamma")) {
    t.gamma = *g;
    t.gamma_source = "/Parameters InitialConditions:gamma";
  }
}

}  // namespace

ParticleTable read_shockbench(const std::filesystem::path& file) {
  int dim = 0;
  {
    const h5::File f(file);
    const auto d = f.attribute_number("/Header", "Dimension");
    if (!d || (*d != 1 && *d != 2 && *d != 3))
      throw ParameterError(file.string() + ": /Header Dimension is missing or not 1, 2 or 3");
    dim = int(*d);
  }
  ParticleTable t;
  t.file = file;
  t.format = SnapshotFormat::shockbench;
  t.dim = dim;
  if (dim == 1) read_in<1>(file, t);
  if (dim == 2) read_in<2>(file, t);
  if (dim == 3) read_in<3>(file, t);
  return t;
}

}  // namespace shockbench::verification
