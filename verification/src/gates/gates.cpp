#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <yaml-cpp/yaml.h>

#include <shockbench/verification/config/embedded_files.hpp>
#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/norms/convergence_fit.hpp>

namespace shockbench::verification {
namespace {

const std::vector<std::string> kQuantities = {"norm",         "order",      "metric",
                                              "conservation", "norm_ratio", "metric_ratio"};

// Every key a gate may have; any other is a misspelling and an error.
constexpr std::array<const char*, 23> kGateKeys = {
    "id",         "case",     "dim",      "variant",   "ladder",
    "resolution", "quantity", "field",    "norm",      "weighting",
    "profile",    "metric",   "absolute", "ratio_dim", "ratio_resolution",
    "set",        "max",      "min",      "reason",    "measured",
    "commit",     "label",    "ranks"};

std::string describe_resolutions(const std::vector<double>& rs) {
  std::string out;
  for (double r : rs) {
    if (!out.empty()) out += ',';
    out += short_text(r);
  }
  return out;
}

const ErrorRow& find_row(const RunOutcome& run, const Gate& g) {
  for (const auto& r : run.errors) {
    if (r.field == g.field && r.weighting == g.weighting && r.profile == g.profile) return r;
  }
  throw ParameterError("gate " + g.id + ": run " + run.folder.string() + " has no row for "
                       + g.field + " " + g.weighting + " " + g.profile);
}

double norm_of(const ErrorRow& r, const std::string& norm) {
  if (norm == "L1") return r.L1;
  if (norm == "L2") return r.L2;
  return r.Linf;
}

}  // namespace

std::vector<Gate> parse_gates(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParameterError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsSequence()) throw ParameterError(source + ": must be a list of gates");
  std::vector<Gate> gates;
  for (const auto& node : root) {
    Gate g;
    // A list item that is not a map has no id to name it by: its position does.
    if (!node.IsMap()) {
      throw ParameterError(source + ": gate " + std::to_string(gates.size() + 1)
                           + " of the list is not a map of keys (id, case, dim, ...)");
    }
    std::string where = source + ": gate ?";
    try {
      if (node["id"]) where = source + ": gate " + node["id"].as<std::string>();
    } catch (const YAML::Exception&) {
      throw ParameterError(where + ": id must be a single name");
    }
    for (const auto& entry : node) {
      std::string key;
      try {
        key = entry.first.as<std::string>();
      } catch (const YAML::Exception&) {
        throw ParameterError(where + ": a key is not a name");
      }
      if (std::find(kGateKeys.begin(), kGateKeys.end(), key) == kGateKeys.end()) {
        std::string allowed;
        for (const char* k : kGateKeys) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
        throw ParameterError(where + ": key '" + key + "' is unknown (allowed: " + allowed + ")");
      }
    }
    auto need = [&](const char* key) {
      if (!node[key]) throw ParameterError(where + ": key '" + std::string(key) + "' is missing");
      return node[key];
    };
    try {
      g.id = need("id").as<std::string>();
      g.case_name = need("case").as<std::string>();
      g.dim = need("dim").as<int>();
      if (node["variant"]) g.variant = node["variant"].as<std::string>();
      if (node["ladder"]) g.resolutions = node["ladder"].as<std::vector<double>>();
      if (node["resolution"]) g.resolutions = {node["resolution"].as<double>()};
      g.quantity = need("quantity").as<std::string>();
      for (const char* k : {"field", "norm", "weighting", "profile", "metric"}) {
        if (!node[k]) continue;
        std::string v = node[k].as<std::string>();
        if (std::string(k) == "field") g.field = v;
        if (std::string(k) == "norm") g.norm = v;
        if (std::string(k) == "weighting") g.weighting = v;
        if (std::string(k) == "profile") g.profile = v;
        if (std::string(k) == "metric") g.metric = v;
      }
      if (node["absolute"]) g.absolute = node["absolute"].as<bool>();
      if (node["ratio_dim"]) g.ratio_dim = node["ratio_dim"].as<int>();
      if (node["ratio_resolution"]) g.ratio_resolution = node["ratio_resolution"].as<double>();
      if (node["set"]) g.overrides = node["set"].as<std::vector<std::string>>();
      if (node["max"]) g.bound = "max", g.threshold = node["max"].as<double>();
      if (node["min"]) g.bound = "min", g.threshold = node["min"].as<double>();
      g.reason = need("reason").as<std::string>();
      if (node["measured"]) g.measured = node["measured"].as<double>();
      if (node["commit"]) g.commit = node["commit"].as<std::string>();
      if (node["label"]) {
        const std::string label = node["label"].as<std::string>();
        if (label != "slow" && label != "accuracy") {
          throw ParameterError(where + ": label '" + label
                               + "' is unknown (allowed: accuracy, slow)");
        }
        g.slow = label == "slow";
      }
      if (node["ranks"]) {
        g.ranks = node["ranks"].as<int>();
        if (g.ranks < 1 || g.ranks > 4096)
          throw ParameterError(where + ": ranks " + std::to_string(g.ranks)
                               + " is out of range (allowed: 1 to 4096)");
        if (g.ranks > 1 && !g.slow)
          throw ParameterError(where + ": ranks " + std::to_string(g.ranks)
                               + " needs label: slow (only slow gates run under mpiexec)");
      }
    } catch (const YAML::Exception& e) {
      throw ParameterError(where + ": " + e.what());
    }
    if (std::find(kQuantities.begin(), kQuantities.end(), g.quantity) == kQuantities.end()) {
      throw ParameterError(
          where + ": quantity '" + g.quantity
          + "' is unknown (allowed: norm, order, metric, conservation, norm_ratio, metric_ratio)");
    }
    if (g.bound.empty()) throw ParameterError(where + ": needs a bound, 'max' or 'min'");
    if (g.resolutions.empty()) throw ParameterError(where + ": needs 'resolution' or 'ladder'");
    if (g.quantity == "metric_ratio") {
      if (g.ratio_dim == 0) g.ratio_dim = g.dim;
      if (g.metric.empty() || !(g.ratio_resolution > 0)) {
        throw ParameterError(where + ": a metric_ratio gate needs 'metric' and 'ratio_resolution'");
      }
    }
    if (g.quantity == "order" && g.resolutions.size() < 2) {
      throw ParameterError(where + ": an order gate needs a ladder of >= 2 resolutions");
    }
    gates.push_back(std::move(g));
  }
  return gates;
}

std::vector<Gate> embedded_gates() {
  for (const auto& f : embedded_files()) {
    if (f.name == "gates.yaml") return parse_gates(std::string(f.contents), "gates.yaml");
  }
  return {};
}

GateResult evaluate_gate(const Gate& g, const RunProvider& run) {
  auto request = [&](double resolution, int dim) {
    return CaseRequest{g.case_name, dim, resolution, g.variant, g.overrides};
  };
  GateResult result;
  std::string what;
  if (g.quantity == "order") {
    std::vector<double> h, e;
    for (double r : g.resolutions) {
      const RunOutcome o = run(request(r, g.dim));
      if (!o.ok) throw std::runtime_error("gate " + g.id + ": run failed: " + o.error);
      const ErrorRow& row = find_row(o, g);
      h.push_back(row.h_mean);
      e.push_back(norm_of(row, g.norm));
    }
    const ConvergenceFit fit = fit_convergence(h, e);
    result.value = fit.order;
    what = "order of " + g.field + " " + g.norm + " (" + g.weighting + ", " + g.profile + ")";
  } else {
    const RunOutcome o = run(request(g.resolutions.front(), g.dim));
    if (!o.ok) throw std::runtime_error("gate " + g.id + ": run failed: " + o.error);
    if (g.quantity == "norm" || g.quantity == "norm_ratio") {
      result.value = norm_of(find_row(o, g), g.norm);
      what = g.field + " " + g.norm + " (" + g.weighting + ", " + g.profile + ")";
      if (g.quantity == "norm_ratio") {
        const RunOutcome other = run(request(g.ratio_resolution, g.ratio_dim));
        if (!other.ok) throw std::runtime_error("gate " + g.id + ": run failed: " + other.error);
        Gate og = g;
        // The other run (1D) has no binned profile: its particle norm is the comparison.
        og.profile = "particles";
        if (og.weighting == "bin") og.weighting = "particle";
        result.value /= norm_of(find_row(other, og), g.norm);
        what += " / the same norm of the " + std::to_string(g.ratio_dim) + "D run";
      }
    } else if (g.quantity == "metric" || g.quantity == "metric_ratio") {
      auto metric_of = [&](const RunOutcome& run_outcome) {
        if (!run_outcome.metrics.contains(g.metric)) {
          throw ParameterError("gate " + g.id + ": metrics.json has no '" + g.metric + "'");
        }
        const double v = run_outcome.metrics[g.metric].get<double>();
        return g.absolute ? std::abs(v) : v;
      };
      result.value = metric_of(o);
      what = g.metric;
      if (g.quantity == "metric_ratio") {
        const RunOutcome other = run(request(g.ratio_resolution, g.ratio_dim));
        if (!other.ok) throw std::runtime_error("gate " + g.id + ": run failed: " + other.error);
        const double below = metric_of(other);
        result.value = below != 0.0 ? result.value / below : INFINITY;
        what = (g.absolute ? "|" + g.metric + "|" : g.metric) + " / the same at resolution "
               + describe_resolutions({g.ratio_resolution});
      }
    } else {
      result.value = o.run["conservation"]["worst_relative_error"][g.metric].get<double>();
      what = "worst relative " + g.metric + " error";
    }
  }
  if (g.absolute && g.quantity != "metric_ratio") {  // a ratio's terms are |.| already
    result.value = std::abs(result.value);
    what = "|" + what + "|";
  }
  result.pass = g.bound == "max" ? result.value <= g.threshold : result.value >= g.threshold;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %s %dD variant %s resolution %s: %s = %.6g, bound %s %.6g: %s", g.id.c_str(),
                g.case_name.c_str(), g.dim, g.variant.c_str(),
                describe_resolutions(g.resolutions).c_str(), what.c_str(), result.value,
                g.bound == "max" ? "<=" : ">=", g.threshold, result.pass ? "PASS" : "FAIL");
  result.message = line;
  return result;
}

}  // namespace shockbench::verification
