#include <cmath>
#include <map>
#include <utility>

#include <shockbench/perf/dashboard_summary.hpp>
#include <shockbench/perf/sample_statistics.hpp>

namespace shockbench::perf {
namespace {

using nlohmann::json;

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json();
}

json record_json(const PerfRecord& r, std::size_t index, double control_ns) {
  const auto& c = r.context;
  return {
      {"index", index},
      {"file", r.file.filename().string()},
      {"commit", r.commit},
      {"commit_date", r.commit_date},
      {"recorded_at", r.recorded_at},
      {"dirty", c.value("git_dirty", false)},
      {"cpu_model", c.value("cpu_model", std::string("unknown"))},
      {"threads", c.contains("threads") ? c["threads"] : json()},
      {"load_average_before",
       c.contains("load_average_before") ? c["load_average_before"] : json()},
      {"load_average_after", c.contains("load_average_after") ? c["load_average_after"] : json()},
      {"control_ns", finite_or_null(control_ns)}};
}

const BenchmarkComparison* row_for(const PerfComparison& c, const std::string& name) {
  for (const auto& r : c.rows) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

}  // namespace

std::string benchmark_family(const std::string& name) {
  return name.substr(0, name.find('/'));
}

json dashboard_summary(const PerfHistory& history, const std::vector<PerfTarget>& targets,
                       const CompareOptions& options) {
  options.validate();
  const auto records = by_commit_date(history);
  std::vector<double> control(records.size());
  double control_ref = std::numeric_limits<double>::quiet_NaN();
  json records_json = json::array();
  for (std::size_t i = 0; i < records.size(); ++i) {
    control[i] = control_time(*records[i], options.metric);
    if (std::isfinite(control[i])) control_ref = control[i];
    records_json.push_back(record_json(*records[i], i, control[i]));
  }

  // Comparisons of record pairs, raw and normalised, computed once per pair.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<PerfComparison, bool>> raw_cache,
      norm_cache;
  const auto comparison = [&](std::size_t a, std::size_t b,
                              bool normalised) -> const PerfComparison* {
    auto& cache = normalised ? norm_cache : raw_cache;
    auto it = cache.find({a, b});
    if (it == cache.end()) {
      CompareOptions o = options;
      o.normalised = normalised;
      std::pair<PerfComparison, bool> entry{{}, false};
      if (!normalised || (std::isfinite(control[a]) && std::isfinite(control[b]))) {
        entry = {compare_records(*records[a], *records[b], o), true};
      }
      it = cache.emplace(std::make_pair(a, b), std::move(entry)).first;
    }
    return it->second.second ? &it->second.first : nullptr;
  };

  // Every benchmark name, in order of first appearance.
  std::vector<std::pair<std::string, std::string>> names;  // name, suite
  for (const auto* r : records) {
    for (const auto& b : r->benchmarks) {
      bool known = false;
      for (const auto& [n, s] : names) known = known || n == b.name;
      if (!known) names.emplace_back(b.name, b.suite);
    }
  }

  json benchmarks = json::array();
  json regressions = json::array();
  for (const auto& [name, suite] : names) {
    std::string quantity(metric_name(options.metric));
    std::string unit = "ns";
    double scale = 1.0;
    json target_index;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (targets[t].benchmark == name && targets[t].max) {
        quantity = targets[t].quantity;
        unit = targets[t].unit;
        scale = targets[t].scale;
        target_index = t;
        break;
      }
    }
    if (target_index.is_null()) {
      // A sibling of a target benchmark (same family, same counter) is drawn in the target's
      // unit too, so the family stays one plot: wendland-c2/3D beside cubic/3D in ns/pair.
      for (const auto& t : targets) {
        if (!t.max || benchmark_family(t.benchmark) != benchmark_family(name)) continue;
        bool has_counter = false;
        for (const auto* r : records) {
          const BenchmarkRuns* b = r->find(name);
          has_counter = has_counter || (b && !quantity_samples(*b, t.quantity, 1.0).empty());
        }
        if (has_counter) {
          quantity = t.quantity;
          unit = t.unit;
          scale = t.scale;
          break;
        }
      }
    }
    json points = json::array();
    json errors = json::array();
    std::optional<std::size_t> previous;
    bool is_control = false;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const BenchmarkRuns* b = records[i]->find(name);
      if (!b) continue;
      is_control = b->is_control();
      if (!b->error.empty()) {
        errors.push_back({{"record", i}, {"message", b->error}});
        continue;
      }
      const auto values = quantity_samples(*b, quantity, scale);
      if (values.empty()) continue;
      const SampleSummary s = summarize(values);
      json p = {{"record", i}, {"n", s.n}, {"median", s.median}, {"q1", s.q1}, {"q3", s.q3}};
      p["normalised"] = json();
      if (std::isfinite(control[i]) && std::isfinite(control_ref)) {
        const double f = control_ref / control[i];
        p["normalised"] = {{"median", s.median * f}, {"q1", s.q1 * f}, {"q3", s.q3 * f}};
      }
      p["vs_previous"] = json();
      if (previous) {
        const auto* raw = comparison(*previous, i, false);
        const auto* norm = comparison(*previous, i, true);
        const BenchmarkComparison* r = raw ? row_for(*raw, name) : nullptr;
        const BenchmarkComparison* n = norm ? row_for(*norm, name) : nullptr;
        if (r) {
          json v = {{"record", *previous},         {"ratio", r->ratio},
                    {"p_value", r->test.p_value},  {"verdict", verdict_name(r->verdict)},
                    {"normalised_ratio", json()},  {"normalised_p_value", json()},
                    {"normalised_verdict", json()}};
          if (n && n->normalised) {
            v["normalised_ratio"] = n->ratio;
            v["normalised_p_value"] = n->test.p_value;
            v["normalised_verdict"] = verdict_name(n->verdict);
          }
          if (!r->control && r->verdict == Verdict::slower) {
            regressions.push_back({{"benchmark", name},
                                   {"record", i},
                                   {"previous", *previous},
                                   {"ratio", r->ratio},
                                   {"p_value", r->test.p_value},
                                   {"normalised", false}});
          }
          if (n && n->normalised && n->verdict == Verdict::slower) {
            regressions.push_back({{"benchmark", name},
                                   {"record", i},
                                   {"previous", *previous},
                                   {"ratio", n->ratio},
                                   {"p_value", n->test.p_value},
                                   {"normalised", true}});
          }
          p["vs_previous"] = std::move(v);
        }
      }
      previous = i;
      points.push_back(std::move(p));
    }
    benchmarks.push_back({{"name", name},
                          {"suite", suite},
                          {"family", benchmark_family(name)},
                          {"control", is_control},
                          {"quantity", quantity},
                          {"unit", unit},
                          {"target", target_index},
                          {"points", points},
                          {"errors", errors}});
  }

  json targets_json = json::array();
  for (const auto& t : targets) {
    json series = json::array();
    json latest;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const TargetStatus s = evaluate_target(t, *records[i]);
      if (!s.has_data) continue;
      series.push_back({{"record", i}, {"value", s.value}, {"met", s.met}});
      latest = series.back();
    }
    targets_json.push_back({{"label", t.label},
                            {"benchmark", t.benchmark},
                            {"baseline", t.baseline},
                            {"quantity", t.quantity},
                            {"unit", t.min_speedup ? std::string("x") : t.unit},
                            {"kind", t.max ? "max" : "min_speedup"},
                            {"bound", t.max ? *t.max : *t.min_speedup},
                            {"series", series},
                            {"latest", latest}});
  }

  json skipped = json::array();
  for (const auto& s : history.skipped) {
    skipped.push_back({{"file", s.file.filename().string()}, {"reason", s.reason}});
  }
  return {{"schema", "shockbench-perf-summary"},
          {"version", 1},
          {"options",
           {{"threshold", options.threshold},
            {"alpha", options.alpha},
            {"metric", metric_name(options.metric)}}},
          {"skipped", skipped},
          {"records", records_json},
          {"control_reference_ns", finite_or_null(control_ref)},
          {"benchmarks", benchmarks},
          {"targets", targets_json},
          {"regressions", regressions}};
}

}  // namespace shockbench::perf
