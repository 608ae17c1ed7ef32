#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include <shockbench/perf/sample_statistics.hpp>
#include <shockbench/perf/targets.hpp>

namespace shockbench::perf {
namespace {

std::string scalar(const YAML::Node& entry, const char* key, const std::string& where,
                   bool required) {
  const YAML::Node v = entry[key];
  if (!v) {
    if (required) throw std::invalid_argument(where + ": '" + key + "' is required");
    return {};
  }
  if (!v.IsScalar()) throw std::invalid_argument(where + ": '" + key + "' must be a scalar");
  return v.as<std::string>();
}

std::optional<double> number(const YAML::Node& entry, const char* key, const std::string& where) {
  const YAML::Node v = entry[key];
  if (!v) return std::nullopt;
  double x = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !(x > 0.0)) {
    throw std::invalid_argument(where + ": '" + key + "' must be a number > 0");
  }
  return x;
}

}  // namespace

std::vector<PerfTarget> perf_targets_from_yaml(std::string_view text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap() || !root["targets"] || !root["targets"].IsSequence()) {
    throw std::invalid_argument(source + ": expected a mapping with a 'targets' list");
  }
  static const std::set<std::string> allowed{"label", "benchmark", "quantity", "scale",
                                             "unit",  "max",       "baseline", "min_speedup"};
  std::vector<PerfTarget> out;
  const YAML::Node list = root["targets"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = source + ": targets[" + std::to_string(i) + "]";
    if (!e.IsMap()) throw std::invalid_argument(where + ": must be a mapping");
    for (const auto& kv : e) {
      const auto key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        throw std::invalid_argument(where + ": unknown key '" + key
                                    + "' (allowed: label, benchmark, quantity, scale, unit, max, "
                                      "baseline, min_speedup)");
      }
    }
    PerfTarget t;
    t.benchmark = scalar(e, "benchmark", where, true);
    t.label = scalar(e, "label", where, false);
    if (t.label.empty()) t.label = t.benchmark;
    if (const auto q = scalar(e, "quantity", where, false); !q.empty()) t.quantity = q;
    if (const auto u = scalar(e, "unit", where, false); !u.empty()) t.unit = u;
    if (const auto s = number(e, "scale", where)) t.scale = *s;
    t.max = number(e, "max", where);
    t.min_speedup = number(e, "min_speedup", where);
    t.baseline = scalar(e, "baseline", where, false);
    if (t.max.has_value() == t.min_speedup.has_value()) {
      throw std::invalid_argument(where + ": give exactly one of 'max' and 'min_speedup'");
    }
    if (t.min_speedup && t.baseline.empty()) {
      throw std::invalid_argument(where + ": 'min_speedup' needs 'baseline' (a benchmark name)");
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<PerfTarget> read_perf_targets(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the targets file");
  std::stringstream s;
  s << in.rdbuf();
  return perf_targets_from_yaml(s.str(), file.string());
}

std::vector<double> quantity_samples(const BenchmarkRuns& runs, const std::string& quantity,
                                     double scale) {
  const std::vector<double>* source = nullptr;
  if (quantity == "cpu_time") {
    source = &runs.cpu_time_ns;
  } else if (quantity == "real_time") {
    source = &runs.real_time_ns;
  } else if (const auto it = runs.counters.find(quantity); it != runs.counters.end()) {
    source = &it->second;
  }
  std::vector<double> out;
  if (!source) return out;
  for (double v : *source) out.push_back(v * scale);
  return out;
}

TargetStatus evaluate_target(const PerfTarget& target, const PerfRecord& record) {
  TargetStatus s;
  const BenchmarkRuns* b = record.find(target.benchmark);
  if (!b || !b->error.empty()) return s;
  const auto values = quantity_samples(*b, target.quantity, target.scale);
  if (values.empty()) return s;
  const double m = median(values);
  if (target.max) {
    s.has_data = true;
    s.value = m;
    s.met = m <= *target.max;
    return s;
  }
  const BenchmarkRuns* base = record.find(target.baseline);
  if (!base || !base->error.empty()) return s;
  const auto base_values = quantity_samples(*base, target.quantity, target.scale);
  if (base_values.empty() || !(m > 0.0)) return s;
  s.has_data = true;
  s.value = median(base_values) / m;
  s.met = s.value >= *target.min_speedup;
  return s;
}

}  // namespace shockbench::perf
