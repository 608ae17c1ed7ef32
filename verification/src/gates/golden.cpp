#include <cmath>
#include <cstdio>

#include <shockbench/verification/gates/golden.hpp>

namespace shockbench::verification {
namespace {

std::string text_of(const nlohmann::json& v) {
  return v.is_null() ? "(absent)" : v.dump();
}

void compare_into(const nlohmann::json& a, const nlohmann::json& b, const std::string& key,
                  double rel_tol, double abs_tol, std::vector<GoldenDifference>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      compare_into(v, b.contains(k) ? b[k] : nlohmann::json(), key + "/" + k, rel_tol, abs_tol,
                   out);
    }
    for (const auto& [k, v] : b.items()) {
      if (!a.contains(k)) out.push_back({key + "/" + k, "(absent)", text_of(v)});
    }
    return;
  }
  if (a.is_number_float() || b.is_number_float()) {
    if (a.is_number() && b.is_number()) {
      const double x = a.get<double>(), y = b.get<double>();
      if (std::abs(y - x) <= rel_tol * std::abs(x) + abs_tol) return;
    }
  } else if (a == b) {
    return;
  }
  out.push_back({key.empty() ? "/" : key, text_of(a), text_of(b)});
}

}  // namespace

std::vector<CaseRequest> golden_requests() {
  return {
      {"sod", 1, 200, "standard", {}},    {"sod", 1, 200, "monaghan92", {}},
      {"sod", 1, 200, "wendland-c4", {}}, {"sod", 2, 50, "cullen-dehnen", {}},
      {"sedov", 2, 32, "standard", {}},   {"sedov", 2, 32, "balsara", {}},
      {"noh", 2, 25, "standard", {}},
  };
}

nlohmann::json golden_values(const CaseRequest& request, const RunOutcome& outcome) {
  nlohmann::json j;
  j["request"] = {{"case", request.case_name},
                  {"dim", request.dim},
                  {"resolution", request.resolution},
                  {"variant", request.variant}};
  j["status"] = outcome.ok ? "ok" : "failed";
  if (!outcome.ok) return j;
  j["particles"] = outcome.run.value("particles", std::int64_t{0});
  j["steps"] = outcome.run.value("steps", std::int64_t{0});
  nlohmann::json errors = nlohmann::json::object();
  for (const ErrorRow& r : outcome.errors) {
    errors[r.field][r.weighting][r.profile] = {{"L1", r.L1}, {"L2", r.L2}, {"Linf", r.Linf}};
  }
  j["errors"] = errors;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [k, v] : outcome.metrics.items()) {
    if (v.is_number()) metrics[k] = v;
  }
  j["metrics"] = metrics;
  const auto& worst = outcome.run["conservation"]["worst_relative_error"];
  j["conservation"] = {{"mass", worst.value("mass", 0.0)}, {"energy", worst.value("energy", 0.0)}};
  return j;
}

std::vector<GoldenDifference> compare_golden(const nlohmann::json& stored,
                                             const nlohmann::json& now, double rel_tol,
                                             double abs_tol) {
  std::vector<GoldenDifference> out;
  compare_into(stored, now, "", rel_tol, abs_tol, out);
  return out;
}

std::filesystem::path golden_file(const std::filesystem::path& dir, const CaseRequest& request) {
  return dir
         / (run_folder_name(request.case_name, request.dim, request.variant, request.resolution)
            + ".json");
}

}  // namespace shockbench::verification
