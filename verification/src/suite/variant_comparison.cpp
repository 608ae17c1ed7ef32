#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <shockbench/verification/suite/variant_comparison.hpp>

namespace shockbench::verification {
namespace {

const std::vector<std::string> kFields = {"rho", "u", "p", "e"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

const std::vector<std::string>& comparison_metrics() {
  static const std::vector<std::string> keys = {
      "beta_error_deg",           "p2_p1_error",
      "rho2_rho1_error",          "corner_pressure_error",
      "bow_shock_standoff",       "mach_stem_height",
      "reflected_shock_roof_x",   "reflected_shock_step_x",
      "step_top_entropy",         "shock_radius_error",
      "post_shock_density_error", "contact_width"};
  return keys;
}

std::vector<CaseComparison> compare_variants(const SuitePlan& plan,
                                             const std::vector<RunOutcome>& outcomes,
                                             const std::vector<SuiteFit>& fits) {
  std::vector<CaseComparison> out;
  auto find_case = [&](const std::string& name, int dim) -> CaseComparison& {
    for (auto& c : out) {
      if (c.case_name == name && c.dim == dim) return c;
    }
    out.push_back({name, dim, kFields, {}, {}});
    return out.back();
  };
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& r = plan.runs[i];
    if (!r.on_ladder) continue;
    CaseComparison& c = find_case(r.request.case_name, r.request.dim);
    VariantRow* row = nullptr;
    for (auto& existing : c.rows) {
      if (existing.variant == r.request.variant) row = &existing;
    }
    if (!row) {
      c.rows.push_back({r.request.variant,
                        0.0,
                        0,
                        0.0,
                        0.0,
                        0.0,
                        std::vector<double>(kFields.size(), kNaN),
                        std::vector<double>(kFields.size(), kNaN),
                        {}});
      row = &c.rows.back();
    }
    const RunOutcome& o = outcomes[i];
    row->ladder_wall_s += o.run.value("wall_s", 0.0);
    if (!o.ok || r.request.resolution < row->resolution) continue;
    row->resolution = r.request.resolution;
    row->particles = o.run.value("particles", std::size_t{0});
    row->neighbours = o.run.value("mean_neighbours", 0.0);
    row->wall_s = o.run.value("wall_s", 0.0);
    row->metrics.clear();
    for (const auto& key : comparison_metrics()) {
      if (o.metrics.contains(key) && o.metrics[key].is_number()) {
        row->metrics[key] = o.metrics[key].get<double>();
      }
    }
    for (std::size_t f = 0; f < kFields.size(); ++f) {
      row->l1[f] = kNaN;
      for (const ErrorRow& e : o.errors) {
        if (e.field == kFields[f] && e.weighting == "particle" && e.profile == "particles") {
          row->l1[f] = e.L1;
        }
      }
    }
  }
  for (const SuiteFit& fit : fits) {
    if (fit.weighting != "particle" || fit.profile != "particles") continue;
    for (auto& c : out) {
      if (c.case_name != fit.case_name || c.dim != fit.dim) continue;
      for (auto& row : c.rows) {
        if (row.variant != fit.variant) continue;
        for (std::size_t f = 0; f < kFields.size(); ++f) {
          if (kFields[f] == fit.field) row.order[f] = fit.fit.order;
        }
      }
    }
  }
  // The best variant per field, among those whose finest run has the common finest resolution.
  for (auto& c : out) {
    double finest = 0.0;
    for (const auto& row : c.rows) finest = std::max(finest, row.resolution);
    c.best.assign(kFields.size(), "");
    for (std::size_t f = 0; f < kFields.size(); ++f) {
      double smallest = std::numeric_limits<double>::infinity();
      for (const auto& row : c.rows) {
        if (row.resolution == finest && std::isfinite(row.l1[f]) && row.l1[f] < smallest) {
          smallest = row.l1[f];
          c.best[f] = row.variant;
        }
      }
    }
  }
  return out;
}

std::string comparison_table(const std::vector<CaseComparison>& cases) {
  std::string out;
  char line[512];
  for (const auto& c : cases) {
    std::snprintf(line, sizeof line,
                  "\n%s %dD (L1 of the finest run, particle mean; order over "
                  "the ladder; * = smallest L1)\n",
                  c.case_name.c_str(), c.dim);
    out += line;
    std::snprintf(line, sizeof line, "  %-16s %6s %9s %6s %9s", "variant", "res", "particles",
                  "neigh", "wall s");
    out += line;
    for (const auto& f : c.fields) {
      std::snprintf(line, sizeof line, " %11s %6s", ("L1 " + f).c_str(), "order");
      out += line;
    }
    out += "\n";
    for (const auto& row : c.rows) {
      std::snprintf(line, sizeof line, "  %-16s %6g %9zu %6.1f %9.2f", row.variant.c_str(),
                    row.resolution, row.particles, row.neighbours, row.ladder_wall_s);
      out += line;
      for (std::size_t f = 0; f < c.fields.size(); ++f) {
        const bool best = c.best[f] == row.variant;
        if (std::isfinite(row.l1[f])) {
          std::snprintf(line, sizeof line, " %10.4e%s", row.l1[f], best ? "*" : " ");
        } else {
          std::snprintf(line, sizeof line, " %11s", "-");
        }
        out += line;
        if (std::isfinite(row.order[f])) {
          std::snprintf(line, sizeof line, " %6.3f", row.order[f]);
        } else {
          std::snprintf(line, sizeof line, " %6s", "-");
        }
        out += line;
      }
      out += "\n";
    }
    // The case metrics of the finest runs, where there are any.
    std::vector<std::string> shown;
    for (const auto& key : comparison_metrics()) {
      for (const auto& row : c.rows) {
        if (row.metrics.count(key)) {
          shown.push_back(key);
          break;
        }
      }
    }
    if (shown.empty()) continue;
    std::snprintf(line, sizeof line, "  %-16s %6s", "metrics", "res");
    out += line;
    for (const auto& key : shown) {
      std::snprintf(line, sizeof line, " %22s", key.c_str());
      out += line;
    }
    out += "\n";
    for (const auto& row : c.rows) {
      std::snprintf(line, sizeof line, "  %-16s %6g", row.variant.c_str(), row.resolution);
      out += line;
      for (const auto& key : shown) {
        const auto it = row.metrics.find(key);
        if (it != row.metrics.end()) {
          std::snprintf(line, sizeof line, " %22.5g", it->second);
        } else {
          std::snprintf(line, sizeof line, " %22s", "-");
        }
        out += line;
      }
      out += "\n";
    }
  }
  return out;
}

nlohmann::json comparison_json(const std::vector<CaseComparison>& cases) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : cases) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : c.rows) {
      nlohmann::json l1 = nlohmann::json::object(), order = nlohmann::json::object();
      for (std::size_t f = 0; f < c.fields.size(); ++f) {
        l1[c.fields[f]] = number_or_null(row.l1[f]);
        order[c.fields[f]] = number_or_null(row.order[f]);
      }
      rows.push_back({{"variant", row.variant},
                      {"resolution", row.resolution},
                      {"particles", row.particles},
                      {"mean_neighbours", row.neighbours},
                      {"wall_s", row.wall_s},
                      {"ladder_wall_s", row.ladder_wall_s},
                      {"L1", l1},
                      {"order", order},
                      {"metrics", row.metrics}});
    }
    nlohmann::json best = nlohmann::json::object();
    for (std::size_t f = 0; f < c.fields.size(); ++f) best[c.fields[f]] = c.best[f];
    j.push_back({{"case", c.case_name}, {"dim", c.dim}, {"variants", rows}, {"best", best}});
  }
  return j;
}

}  // namespace shockbench::verification
