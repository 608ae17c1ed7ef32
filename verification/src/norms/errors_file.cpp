#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/norms/errors_file.hpp>

namespace shockbench::verification {
namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled (masks read
// "x in [-0.4, 0.4]").
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string errors_csv(const std::vector<ErrorRow>& rows) {
  std::string out =
      "case,variant,dim,resolution,field,weighting,profile,mask,n,h_mean,L1,L2,Linf,time,steps,"
      "wall_s\n";
  for (const auto& r : rows) {
    out += csv_field(r.case_name) + "," + csv_field(r.variant) + "," + std::to_string(r.dim) + ","
           + exact_text(r.resolution) + "," + csv_field(r.field) + "," + csv_field(r.weighting)
           + "," + csv_field(r.profile) + "," + csv_field(r.mask) + "," + std::to_string(r.n) + ","
           + exact_text(r.h_mean) + "," + exact_text(r.L1) + "," + exact_text(r.L2) + ","
           + exact_text(r.Linf) + "," + exact_text(r.time) + "," + std::to_string(r.steps) + ","
           + exact_text(r.wall_s) + "\n";
  }
  return out;
}

nlohmann::json errors_json(const std::vector<ErrorRow>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : rows) {
    j.push_back({{"case", r.case_name},
                 {"variant", r.variant},
                 {"dim", r.dim},
                 {"resolution", r.resolution},
                 {"field", r.field},
                 {"weighting", r.weighting},
                 {"profile", r.profile},
                 {"mask", r.mask},
                 {"n", r.n},
                 {"h_mean", r.h_mean},
                 {"L1", r.L1},
                 {"L2", r.L2},
                 {"Linf", r.Linf},
                 {"time", r.time},
                 {"steps", r.steps},
                 {"wall_s", r.wall_s}});
  }
  return j;
}

std::vector<ErrorRow> errors_from_json(const nlohmann::json& j) {
  std::vector<ErrorRow> rows;
  for (const auto& e : j) {
    ErrorRow r;
    r.case_name = e.at("case");
    r.variant = e.at("variant");
    r.dim = e.at("dim");
    r.resolution = e.at("resolution");
    r.field = e.at("field");
    r.weighting = e.at("weighting");
    r.profile = e.at("profile");
    r.mask = e.at("mask");
    r.n = e.at("n");
    r.h_mean = e.at("h_mean");
    r.L1 = e.at("L1");
    r.L2 = e.at("L2");
    r.Linf = e.at("Linf");
    r.time = e.at("time");
    r.steps = e.at("steps");
    r.wall_s = e.at("wall_s");
    rows.push_back(std::move(r));
  }
  return rows;
}

void write_errors_files(const std::filesystem::path& dir, const std::vector<ErrorRow>& rows) {
  solver::write_file_atomically(dir / "errors.csv", errors_csv(rows));
  solver::write_file_atomically(dir / "errors.json", errors_json(rows).dump(1) + "\n");
}

std::vector<ErrorRow> read_errors_file(const std::filesystem::path& dir) {
  const auto path = dir / "errors.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    return errors_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": malformed errors file: " + e.what());
  }
}

}  // namespace shockbench::verification
