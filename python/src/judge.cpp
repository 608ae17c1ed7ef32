// shockbench.judge (judge.hpp): a file goes through judge_snapshots as the program's files do, and
// arrays through table_from_columns (the text-columns format's names and checks) and
// judge_tables; the rows come back through errors_json, so that their keys and values are those
// of errors.json.

#include "judge.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "arguments.hpp"
#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/judge/judge.hpp>
#include <shockbench/verification/norms/errors_file.hpp>
#include <shockbench/verification/snapshots/snapshot_formats.hpp>

namespace shockbench::python {
namespace {

namespace sv = shockbench::verification;

// Any shape of numbers, read as contiguous doubles (as the positions of the exact solutions).
using Values = Positions;
using Columns = std::map<std::string, std::vector<double>>;

// The particles of the array route, by the names of the text-columns format.
struct Arrays {
  std::optional<Values> x, y, z, vx, vy, vz, positions, velocities, m, rho, p, u, h;
  std::optional<double> time, gamma;
  std::optional<std::string> variant;

  bool any() const {
    return x || y || z || vx || vy || vz || positions || velocities || m || rho || p || u || h
           || time || gamma || variant;
  }
};

// A value as errors.json and metrics.json hold it: JSON has no NaN or infinity, so the files
// write null, and so does this.
py::object to_python(const nlohmann::json& j) {
  using Type = nlohmann::json::value_t;
  switch (j.type()) {
    case Type::boolean:
      return py::bool_(j.get<bool>());
    case Type::number_integer:
      return py::int_(j.get<std::int64_t>());
    case Type::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case Type::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case Type::string:
      return py::str(j.get<std::string>());
    case Type::array: {
      py::list out;
      for (const auto& e : j) out.append(to_python(e));
      return out;
    }
    case Type::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = to_python(value);
      return out;
    }
    default:
      return py::none();
  }
}

std::string shape_text(const Values& a) {
  std::string out = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) out += (k ? ", " : "") + std::to_string(a.shape(k));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

std::vector<double> column(const Checker& check, const char* name, const Values& a) {
  if (a.ndim() != 1)
    check.fail(std::string(name) + ".shape", shape_text(a), "(N,): one value per particle");
  return std::vector<double>(a.data(), a.data() + a.size());
}

// Positions or velocities of shape (N,) or (N, k) as named columns: the first `dim` of them (all
// when dim is 0), as judge counts SWIFT's three coordinate columns; returns how many.
int split(const Checker& check, const char* name, const Values& a, int dim,
          const char* const names[3], Columns& out) {
  if (a.ndim() == 1) {
    out[names[0]] = column(check, name, a);
    return 1;
  }
  if (a.ndim() != 2 || a.shape(1) < 1 || a.shape(1) > 3)
    check.fail(std::string(name) + ".shape", shape_text(a), "(N,) or (N, k) with k = 1, 2, 3");
  const auto n = static_cast<std::size_t>(a.shape(0)), k = static_cast<std::size_t>(a.shape(1));
  const std::size_t used = dim > 0 ? std::min<std::size_t>(dim, k) : k;
  for (std::size_t c = 0; c < used; ++c) {
    std::vector<double>& values = out[names[c]];
    values.resize(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = a.data()[i * k + c];
  }
  return int(used);
}

Columns columns_of(const Checker& check, const Arrays& a, int dim) {
  static const char* const kXyz[3] = {"x", "y", "z"};
  static const char* const kV[3] = {"vx", "vy", "vz"};
  Columns out;
  int d = dim;
  if (a.positions) {
    if (a.x || a.y || a.z)
      check.fail("positions", "given with x, y or z", "one of positions and x, y, z");
    d = split(check, "positions", *a.positions, dim, kXyz, out);
  } else {
    const std::optional<Values>* xyz[3] = {&a.x, &a.y, &a.z};
    for (int k = 0; k < 3; ++k) {
      if (*xyz[k]) {
        out[kXyz[k]] = column(check, kXyz[k], **xyz[k]);
        d = k + 1;
      }
    }
  }
  if (a.velocities) {
    if (a.vx || a.vy || a.vz)
      check.fail("velocities", "given with vx, vy or vz", "one of velocities and vx, vy, vz");
    split(check, "velocities", *a.velocities, d, kV, out);
  } else {
    const std::optional<Values>* v[3] = {&a.vx, &a.vy, &a.vz};
    for (int k = 0; k < 3; ++k) {
      if (*v[k]) out[kV[k]] = column(check, kV[k], **v[k]);
    }
  }
  const std::pair<const char*, const std::optional<Values>*> scalars[] = {
      {"m", &a.m}, {"rho", &a.rho}, {"p", &a.p}, {"u", &a.u}, {"h", &a.h}};
  for (const auto& [name, values] : scalars) {
    if (*values) out[name] = column(check, name, **values);
  }
  return out;
}

py::dict result(const sv::JudgeResult& r, bool from_file) {
  const sv::JudgedSnapshot& s = r.snapshots.front();
  py::dict out;
  out["case"] = r.case_name;
  out["dim"] = r.dim;
  out["snapshot"] = from_file ? py::object(py::str(s.table.file.string())) : py::none();
  out["format"] = from_file ? std::string(sv::to_string(s.table.format)) : std::string("arrays");
  out["variant"] = s.run.request.variant;
  out["resolution"] = s.run.request.resolution;
  out["particles"] = s.table.size();
  out["time"] = s.time;
  out["gamma"] = s.gamma;
  out["errors"] = to_python(sv::errors_json(s.outcome.errors));
  out["metrics"] = to_python(s.outcome.metrics);
  out["notes"] = s.table.notes;
  out["units"] = s.table.units.empty() ? py::object(py::none()) : py::str(s.table.units);
  return out;
}

py::dict judge(const std::optional<std::filesystem::path>& path, const std::string& case_name,
               const std::string& format, int dim, const std::vector<std::string>& sets,
               std::optional<double> resolution, const Arrays& a) {
  const Checker check{"judge"};
  if (dim < 0 || dim > 3) check.fail("dim", std::to_string(dim), "0 (the snapshot's own), 1, 2, 3");
  if (resolution) check.positive("resolution", *resolution);
  if (path && a.any()) check.fail("path", "given with arrays", "a snapshot file or arrays");
  if (!path) {
    if (!a.any())
      check.fail("path", "None without arrays",
                 "a snapshot file, or arrays: x (or positions), vx (or velocities), m, rho or h, "
                 "p or u, time");
    if (format != "auto")
      check.fail("format", "'" + format + "'", "'auto' with arrays, whose layout it cannot name");
    if (a.time) check.positive("time", *a.time);
    if (a.gamma) check.gamma(*a.gamma);
    if (a.variant && a.variant->empty()) check.fail("variant", "''", "a name");
  }
  sv::JudgeRequest request;
  request.case_name = case_name;
  request.dim = dim;
  request.overrides = sets;
  if (resolution) request.resolutions = {*resolution};
  try {
    const sv::CaseLibrary library = sv::CaseLibrary::embedded();
    sv::JudgeResult r;
    if (path) {
      request.format = sv::parse_snapshot_format(format);
      request.snapshots = {*path};
      const py::gil_scoped_release unlocked;
      r = sv::judge_snapshots(library, request, nullptr);
    } else {
      sv::ParticleTable table = sv::table_from_columns("arrays", columns_of(check, a, dim));
      table.time = a.time;
      if (a.gamma) {
        table.gamma = *a.gamma;
        table.gamma_source = "the gamma argument";
      }
      table.variant = a.variant.value_or("arrays");
      std::vector<sv::ParticleTable> tables;
      tables.push_back(std::move(table));
      const py::gil_scoped_release unlocked;
      r = sv::judge_tables(library, request, std::move(tables), nullptr);
    }
    return result(r, path.has_value());
  } catch (const std::invalid_argument& e) {  // ParameterError, as the program reports it
    throw py::value_error(std::string("shockbench.judge: ") + e.what());
  }
}

}  // namespace

void define_judge(py::module_& m) {
  m.def(
      "judge",
      [](const std::optional<std::filesystem::path>& path, const std::string& case_name,
         const std::string& format, int dim, const std::vector<std::string>& sets,
         std::optional<double> resolution, std::optional<Values> x, std::optional<Values> y,
         std::optional<Values> z, std::optional<Values> vx, std::optional<Values> vy,
         std::optional<Values> vz, std::optional<Values> positions,
         std::optional<Values> velocities, std::optional<Values> m, std::optional<Values> rho,
         std::optional<Values> p, std::optional<Values> u, std::optional<Values> h,
         std::optional<double> time, std::optional<double> gamma,
         std::optional<std::string> variant) {
        const Arrays a{x, y,   z, vx, vy, vz,   positions, velocities,
                       m, rho, p, u,  h,  time, gamma,     variant};
        return judge(path, case_name, format, dim, sets, resolution, a);
      },
      py::arg("path") = py::none(), py::kw_only(), py::arg("case"), py::arg("format") = "auto",
      py::arg("dim") = 0, py::arg("sets") = std::vector<std::string>{},
      py::arg("resolution") = py::none(), py::arg("x") = py::none(), py::arg("y") = py::none(),
      py::arg("z") = py::none(), py::arg("vx") = py::none(), py::arg("vy") = py::none(),
      py::arg("vz") = py::none(), py::arg("positions") = py::none(),
      py::arg("velocities") = py::none(), py::arg("m") = py::none(), py::arg("rho") = py::none(),
      py::arg("p") = py::none(), py::arg("u") = py::none(), py::arg("h") = py::none(),
      py::arg("time") = py::none(), py::arg("gamma") = py::none(), py::arg("variant") = py::none(),
      "Judge one snapshot against case `case`'s exact solution as `shockbench judge` does: a file "
      "(path; format 'auto', 'swift', 'phantom', 'shockbench' or 'columns') or arrays named as the "
      "text columns are (x, y, z or positions (N, d); vx, vy, vz or velocities; m; rho or h; p "
      "or u; time; gamma, default the case's; variant, the rows' name for the code, default "
      "'arrays'). sets are --set's 'Section:key=value' (Snapshot:time, Snapshot:eta, "
      "Snapshot:origin among them); resolution labels the rows (default: the file's own, else "
      "the particle count). Keys: case, dim, snapshot, format, variant, resolution, particles, "
      "time, gamma, errors (the rows of errors.json, as dicts), metrics (metrics.json's), "
      "notes, units (what was assumed of the file's units, or None).");
}

}  // namespace shockbench::python
