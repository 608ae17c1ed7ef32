#pragma once
// The errors file of a run (docs/output-files.md): one row per (case, variant, resolution,
// field, weighting, profile) with the norms and what they were taken over. CSV for people, JSON
// for tools; convergence fits read only these files.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shockbench::verification {

struct ErrorRow {
  std::string case_name;
  std::string variant;
  int dim = 1;
  double resolution = 0.0;  // particles per unit length on the densest lattice
  std::string field;        // rho, u, p, e
  std::string weighting;    // "particle" (plain mean) or "volume" (m/rho weighted)
  std::string profile;      // "particles", or "binned-x" / "binned-r" (norms of the binned profile)
  std::string mask;     // human-readable: what was excluded, e.g. "jumps 3h; origin 3h" or "none"
  std::size_t n = 0;    // particles (or bins) in the norm
  double h_mean = 0.0;  // mean particle spacing (m/rho)^(1/d), the convergence abscissa
  double L1 = 0.0, L2 = 0.0, Linf = 0.0;
  double time = 0.0;  // simulated time of the snapshot
  std::size_t steps = 0;
  double wall_s = 0.0;
};

std::string errors_csv(const std::vector<ErrorRow>& rows);
nlohmann::json errors_json(const std::vector<ErrorRow>& rows);
std::vector<ErrorRow> errors_from_json(const nlohmann::json& j);

// Writes errors.csv and errors.json into `dir`, each atomically.
void write_errors_files(const std::filesystem::path& dir, const std::vector<ErrorRow>& rows);
// Reads `dir`/errors.json; throws std::runtime_error naming the file if missing or malformed.
std::vector<ErrorRow> read_errors_file(const std::filesystem::path& dir);

}  // namespace shockbench::verification
