#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include <shockbench/verification/config/build_info.hpp>
#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/suite/suite_results.hpp>
#include <shockbench/verification/suite/variant_comparison.hpp>

namespace shockbench::verification {
namespace {

std::string resolutions_text(const std::vector<double>& rs) {
  if (rs.size() > 2) return formatted("%g", rs.front()) + "-" + formatted("%g", rs.back());
  std::string out;
  for (double r : rs) {
    if (!out.empty()) out += ',';
    out += formatted("%g", r);
  }
  return out;
}

const RunOutcome* find_outcome(const SuitePlan& plan, const std::vector<RunOutcome>& outcomes,
                               const CaseRequest& request) {
  const std::string folder = suite_folder_name(request);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (plan.runs[i].folder == folder) return &outcomes[i];
  }
  return nullptr;
}

std::string quantity_field(const Gate& g) {
  if (g.quantity == "metric" || g.quantity == "metric_ratio") return g.metric;
  if (g.quantity == "conservation") return g.metric;
  return g.field;
}

std::string quantity_norm(const Gate& g) {
  if (g.quantity == "order") return "order(" + g.norm + ")";
  if (g.quantity == "norm_ratio") return g.norm + "/" + std::to_string(g.ratio_dim) + "D";
  if (g.quantity == "metric") return g.absolute ? "|metric|" : "metric";
  if (g.quantity == "metric_ratio") {
    char text[64];
    std::snprintf(text, sizeof text, "|metric| / n=%g", g.ratio_resolution);
    return text;
  }
  if (g.quantity == "conservation") return "rel.err";
  return g.norm;
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

std::vector<SuiteGate> judge_gates(const SuitePlan& plan, const std::vector<RunOutcome>& outcomes) {
  std::vector<SuiteGate> out;
  for (const Gate& g : plan.gates) {
    SuiteGate sg;
    sg.gate = g;
    auto provider = [&](const CaseRequest& r) -> RunOutcome {
      CaseRequest resolved = r;
      const RunOutcome* o = find_outcome(plan, outcomes, resolved);
      if (!o) throw std::runtime_error("the suite has no run " + suite_folder_name(resolved));
      const bool uses_norm =
          g.quantity == "norm" || g.quantity == "order" || g.quantity == "norm_ratio";
      if (uses_norm && sg.mask.empty() && o->ok) {
        for (const auto& row : o->errors) {
          if (row.field == g.field && row.weighting == g.weighting && row.profile == g.profile) {
            sg.mask = row.mask;
          }
        }
      }
      return *o;
    };
    try {
      sg.result = evaluate_gate(g, provider);
    } catch (const std::exception& e) {
      sg.error = e.what();
      sg.result.pass = false;
      sg.result.value = std::nan("");
      sg.result.message = g.id + ": not judged: " + sg.error;
    }
    out.push_back(std::move(sg));
  }
  return out;
}

std::vector<SuiteFit> fit_suite(const SuitePlan& plan, const std::vector<RunOutcome>& outcomes) {
  // Ladder runs grouped by case, dimension and variant, in plan order (coarse to fine).
  std::map<std::string, std::vector<std::size_t>> groups;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& r = plan.runs[i];
    if (!r.on_ladder || !outcomes[i].ok) continue;
    const std::string key =
        r.request.case_name + "|" + std::to_string(r.request.dim) + "|" + r.request.variant;
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(i);
  }
  std::vector<SuiteFit> fits;
  for (const auto& key : order) {
    const auto& members = groups[key];
    if (members.size() < 2) continue;
    const auto& first = outcomes[members.front()];
    for (const ErrorRow& row : first.errors) {
      SuiteFit f;
      f.case_name = plan.runs[members.front()].request.case_name;
      f.dim = plan.runs[members.front()].request.dim;
      f.variant = plan.runs[members.front()].request.variant;
      f.field = row.field;
      f.weighting = row.weighting;
      f.profile = row.profile;
      bool usable = true;
      for (std::size_t i : members) {
        const ErrorRow* match = nullptr;
        for (const ErrorRow& other : outcomes[i].errors) {
          if (other.field == row.field && other.weighting == row.weighting
              && other.profile == row.profile) {
            match = &other;
          }
        }
        if (!match || !(match->L1 > 0) || !std::isfinite(match->L1) || !(match->h_mean > 0)) {
          usable = false;
          break;
        }
        f.resolution.push_back(plan.runs[i].request.resolution);
        f.h.push_back(match->h_mean);
        f.error.push_back(match->L1);
      }
      if (!usable) continue;
      try {
        f.fit = fit_convergence(f.h, f.error);
      } catch (const std::invalid_argument&) {
        continue;  // e.g. two runs with the same spacing
      }
      fits.push_back(std::move(f));
    }
  }
  return fits;
}

nlohmann::json results_json(const SuiteHeader& header, const SuitePlan& plan,
                            const std::vector<RunOutcome>& outcomes,
                            const std::vector<SuiteGate>& gates,
                            const std::vector<SuiteFit>& fits) {
  nlohmann::json j;
  j["suite"] = header.suite;
  j["git_commit"] = git_commit();
  j["code_version"] = code_version();
  j["build_flags"] = build_flags();
  j["machine"] = machine_description();
  j["started"] = header.started;
  j["wall_s"] = header.wall_s;
  j["variants"] = header.variants;
  j["expected_order"] = 1.0;  // every case so far is discontinuous: first order
  j["comparison_metrics"] = comparison_metrics();  // the report's metrics table reads these
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& r = plan.runs[i];
    const auto& o = outcomes[i];
    runs.push_back({{"folder", "runs/" + r.folder},
                    {"case", r.request.case_name},
                    {"dim", r.request.dim},
                    {"variant", r.request.variant},
                    {"resolution", r.request.resolution},
                    {"overrides", r.request.overrides},
                    {"on_ladder", r.on_ladder},
                    {"status", o.ok ? "ok" : "failed"},
                    {"error", o.error},
                    {"run", o.run}});
  }
  j["runs"] = runs;
  nlohmann::json conv = nlohmann::json::array();
  for (const auto& f : fits) {
    conv.push_back({{"case", f.case_name},
                    {"dim", f.dim},
                    {"variant", f.variant},
                    {"field", f.field},
                    {"weighting", f.weighting},
                    {"profile", f.profile},
                    {"norm", f.norm},
                    {"resolution", f.resolution},
                    {"h", f.h},
                    {"error", f.error},
                    {"order", f.fit.order},
                    {"standard_error", number_or_null(f.fit.standard_error)},
                    {"ci95", std::isfinite(f.fit.standard_error)
                                 ? nlohmann::json{f.fit.ci95_low, f.fit.ci95_high}
                                 : nlohmann::json(nullptr)},
                    {"r_squared", f.fit.r_squared},
                    {"pair_rates", f.fit.pair_rates},
                    {"expected_order", 1.0}});
  }
  j["convergence"] = conv;
  nlohmann::json gs = nlohmann::json::array();
  std::size_t passed = 0;
  for (const auto& sg : gates) {
    const Gate& g = sg.gate;
    passed += sg.result.pass ? 1 : 0;
    gs.push_back({{"id", g.id},
                  {"case", g.case_name},
                  {"dim", g.dim},
                  {"variant", g.variant},
                  {"resolution", g.resolutions.size() == 1 ? nlohmann::json(g.resolutions[0])
                                                           : nlohmann::json(nullptr)},
                  {"ladder", g.resolutions},
                  {"quantity", g.quantity},
                  {"field", quantity_field(g)},
                  {"norm", g.quantity == "order" ? "order" : quantity_norm(g)},
                  {"weighting", g.weighting},
                  {"profile", g.profile},
                  {"mask", sg.mask},
                  {"bound", g.bound},
                  {"threshold", g.threshold},
                  {"value", number_or_null(sg.result.value)},
                  {"pass", sg.result.pass},
                  {"message", sg.result.message},
                  {"error", sg.error},
                  {"reason", g.reason},
                  {"measured", g.measured ? nlohmann::json(*g.measured) : nlohmann::json(nullptr)},
                  {"measured_commit", g.commit}});
  }
  j["gates"] = gs;
  std::size_t runs_ok = 0;
  for (const auto& o : outcomes) runs_ok += o.ok ? 1 : 0;
  j["totals"] = {{"gates", gates.size()},
                 {"gates_passed", passed},
                 {"runs", outcomes.size()},
                 {"runs_ok", runs_ok}};
  return j;
}

std::string gate_table(const std::vector<SuiteGate>& gates, const SuitePlan& plan,
                       const std::vector<RunOutcome>& outcomes) {
  std::vector<const SuiteGate*> rows;
  for (const auto& g : gates) rows.push_back(&g);
  std::stable_sort(rows.begin(), rows.end(), [](const SuiteGate* a, const SuiteGate* b) {
    return !a->result.pass && b->result.pass;
  });
  std::string out;
  char line[512];
  // The gate's id first: rows that differ only in an override (the wedge sweep) stay apart.
  std::size_t id_width = 2;
  for (const SuiteGate* sg : rows) id_width = std::max(id_width, sg->gate.id.size());
  const int w = static_cast<int>(id_width);
  std::snprintf(line, sizeof line, "%-6s %-*s %-15s %-3s %-15s %-10s %-26s %-9s %-9s %11s %12s\n",
                "result", w, "id", "case", "dim", "variant", "resolution", "field", "norm",
                "weighting", "value", "bound");
  out += line;
  std::size_t passed = 0;
  for (const SuiteGate* sg : rows) {
    const Gate& g = sg->gate;
    passed += sg->result.pass ? 1 : 0;
    const std::string value =
        sg->error.empty() ? formatted("%.4g", sg->result.value) : "not judged";
    const std::string bound =
        std::string(g.bound == "max" ? "<= " : ">= ") + formatted("%.4g", g.threshold);
    const bool uses_norm =
        g.quantity == "norm" || g.quantity == "order" || g.quantity == "norm_ratio";
    std::snprintf(line, sizeof line, "%-6s %-*s %-15s %-3d %-15s %-10s %-26s %-9s %-9s %11s %12s\n",
                  sg->result.pass ? "PASS" : "FAIL", w, g.id.c_str(), g.case_name.c_str(), g.dim,
                  g.variant.c_str(), resolutions_text(g.resolutions).c_str(),
                  quantity_field(g).c_str(), quantity_norm(g).c_str(),
                  uses_norm ? g.weighting.c_str() : "-", value.c_str(), bound.c_str());
    out += line;
    if (!sg->result.pass) {
      out += "        " + (sg->error.empty() ? sg->result.message : sg->error) + "\n";
      out += "        reason: " + g.reason + "\n";
    }
  }
  std::size_t failed_runs = 0;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].ok) continue;
    if (failed_runs++ == 0) out += "\nruns that failed:\n";
    out += "  " + plan.runs[i].folder + ": " + outcomes[i].error + "\n";
  }
  std::snprintf(line, sizeof line, "\n%zu of %zu gates passed; %zu of %zu runs finished\n", passed,
                gates.size(), outcomes.size() - failed_runs, outcomes.size());
  out += line;
  return out;
}

}  // namespace shockbench::verification
