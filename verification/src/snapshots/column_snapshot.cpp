// Plain text columns: a header line naming the columns (x, y, z, vx, vy, vz, m, rho, p, u, h in
// any order, a leading '#' allowed), then one particle a line; commas or whitespace separate the
// fields, lines starting with '#' are comments. Time and gamma are not in the file.

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "snapshots/format_readers.hpp"

#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/config/text_input.hpp>

namespace shockbench::verification {
namespace {

const std::vector<std::string> kColumns = {"x", "y",   "z", "vx", "vy", "vz",
                                           "m", "rho", "p", "u",  "h"};
const char* const kVelocity[3] = {"vx", "vy", "vz"};
const char* const kScalars[5] = {"m", "rho", "p", "u", "h"};

std::string allowed_columns() {
  std::string out;
  for (const auto& c : kColumns) out += (out.empty() ? "" : ", ") + c;
  return out;
}

std::vector<std::string> split(const std::string& line, bool commas) {
  std::vector<std::string> out;
  if (commas) {
    std::stringstream s(line);
    for (std::string item; std::getline(s, item, ',');) {
      const auto a = item.find_first_not_of(" \t\r"), b = item.find_last_not_of(" \t\r");
      out.push_back(a == std::string::npos ? "" : item.substr(a, b - a + 1));
    }
    if (!line.empty() && line.back() == ',') out.push_back("");
  } else {
    std::stringstream s(line);
    for (std::string item; s >> item;) out.push_back(item);
  }
  return out;
}

// The dimension the coordinate columns give, checking that each coordinate has its velocity and
// no velocity lacks its coordinate; `what` names the file or the arrays in messages.
int column_dimension(const std::string& what, const std::map<std::string, std::size_t>& column) {
  const bool has_y = column.count("y"), has_z = column.count("z");
  if (!column.count("x") || (has_z && !has_y))
    throw ParameterError(what + ": the columns need x (1D), x, y (2D) or x, y, z (3D)");
  const int dim = has_z ? 3 : has_y ? 2 : 1;
  for (int k = 0; k < 3; ++k) {
    if (k < dim && !column.count(kVelocity[k]))
      throw ParameterError(what + ": a " + std::to_string(dim) + "D file needs column "
                           + kVelocity[k]);
    if (k >= dim && column.count(kVelocity[k]))
      throw ParameterError(what + ": column " + kVelocity[k] + " without a coordinate " + "xyz"[k]
                           + " (a " + std::to_string(dim) + "D file)");
  }
  return dim;
}

}  // namespace

ParticleTable read_columns(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParameterError(name + ": cannot be read");
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  if (text.find('\0') != std::string::npos)
    throw ParameterError(name + ": unknown layout: a binary file that is not HDF5 (judge reads "
                                "SWIFT, Phantom and ShockBench HDF5, or text columns)");
  std::stringstream lines(text);
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  bool commas = false;
  while (std::getline(lines, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string body = line;
    if (!body.empty() && body[0] == '#') body.erase(0, 1);
    if (body.find_first_not_of(" \t") == std::string::npos) continue;
    commas = body.find(',') != std::string::npos;
    header = split(body, commas);
    break;
  }
  if (header.empty())
    throw ParameterError(name + ": empty: no header line naming columns (" + allowed_columns()
                         + ")");
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (std::find(kColumns.begin(), kColumns.end(), header[k]) == kColumns.end())
      throw ParameterError(name + ": unknown layout: not HDF5, and as text columns its header '"
                           + header[k] + "' is not one of " + allowed_columns());
    if (!column.emplace(header[k], k).second)
      throw ParameterError(name + ": column '" + header[k] + "' appears twice in the header");
  }
  ParticleTable t;
  t.file = file;
  t.format = SnapshotFormat::columns;
  t.variant = "columns";
  t.dim = column_dimension(name, column);
  std::array<std::vector<double>*, 5> scalars = {&t.m, &t.rho, &t.p, &t.u, &t.h};
  while (std::getline(lines, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos
        || line[line.find_first_not_of(" \t")] == '#')
      continue;
    const std::vector<std::string> fields = split(line, commas);
    if (fields.size() != header.size())
      throw ParameterError(name + ": line " + std::to_string(line_no) + " has "
                           + std::to_string(fields.size()) + " fields, the header names "
                           + std::to_string(header.size()));
    auto value = [&](const std::string& col) {
      const std::size_t k = column.at(col);
      try {
        return parse_number(fields[k], col);
      } catch (const std::invalid_argument& e) {
        throw ParameterError(name + ": line " + std::to_string(line_no) + ": " + e.what());
      }
    };
    std::array<double, 3> x = {0.0, 0.0, 0.0}, v = {0.0, 0.0, 0.0};
    for (int k = 0; k < t.dim; ++k) {
      x[k] = value(std::string(1, "xyz"[k]));
      v[k] = value(kVelocity[k]);
    }
    t.x.push_back(x);
    t.v.push_back(v);
    for (int s = 0; s < 5; ++s) {
      if (column.count(kScalars[s])) scalars[s]->push_back(value(kScalars[s]));
    }
  }
  if (t.x.empty()) throw ParameterError(name + ": the header is followed by no particle");
  return t;
}

ParticleTable table_from_columns(const std::string& name,
                                 const std::map<std::string, std::vector<double>>& columns) {
  std::map<std::string, std::size_t> column;
  const std::size_t n = columns.empty() ? 0 : columns.begin()->second.size();
  for (const auto& [key, values] : columns) {
    if (std::find(kColumns.begin(), kColumns.end(), key) == kColumns.end())
      throw ParameterError(name + ": column '" + key + "' is not one of " + allowed_columns());
    if (values.size() != n)
      throw ParameterError(name + ": column " + key + " has " + std::to_string(values.size())
                           + " values, column " + columns.begin()->first + " " + std::to_string(n)
                           + " (one per particle)");
    column.emplace(key, column.size());
  }
  ParticleTable t;
  t.file = name;
  t.format = SnapshotFormat::columns;
  t.variant = "columns";
  t.dim = column_dimension(name, column);
  if (n == 0) throw ParameterError(name + ": the columns hold no particle");
  t.x.assign(n, {0.0, 0.0, 0.0});
  t.v.assign(n, {0.0, 0.0, 0.0});
  for (int k = 0; k < t.dim; ++k) {
    const std::vector<double>& x = columns.at(std::string(1, "xyz"[k]));
    const std::vector<double>& v = columns.at(kVelocity[k]);
    for (std::size_t i = 0; i < n; ++i) {
      t.x[i][k] = x[i];
      t.v[i][k] = v[i];
    }
  }
  std::array<std::vector<double>*, 5> scalars = {&t.m, &t.rho, &t.p, &t.u, &t.h};
  for (int s = 0; s < 5; ++s) {
    if (const auto it = columns.find(kScalars[s]); it != columns.end()) *scalars[s] = it->second;
  }
  return t;
}

}  // namespace shockbench::verification
