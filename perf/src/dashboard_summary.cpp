#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

using Records = std::vector<const PerfRecord*>;

// Comparisons of record pairs, raw and normalised, each computed once: every benchmark's point
// asks for the pair (previous record, this record).
class PairComparisons {
 public:
  PairComparisons(const Records& records, const std::vector<double>& control,
                  const CompareOptions& options)
      : records_(records), control_(control), options_(options) {}

  // Null when a normalised comparison lacks a control time on either side.
  const PerfComparison* get(std::size_t a, std::size_t b, bool normalised) {
    auto& cache = normalised ? normalised_ : raw_;
    auto it = cache.find({a, b});
    if (it == cache.end()) {
      CompareOptions o = options_;
      o.normalised = normalised;
      std::pair<PerfComparison, bool> entry{{}, false};
      if (!normalised || (std::isfinite(control_[a]) && std::isfinite(control_[b]))) {
        entry = {compare_records(*records_[a], *records_[b], o), true};
      }
      it = cache.emplace(std::make_pair(a, b), std::move(entry)).first;
    }
    return it->second.second ? &it->second.first : nullptr;
  }

 private:
  const Records& records_;
  const std::vector<double>& control_;
  const CompareOptions& options_;
  std::map<std::pair<std::size_t, std::size_t>, std::pair<PerfComparison, bool>> raw_, normalised_;
};

// Every benchmark name with its suite, in order of first appearance.
std::vector<std::pair<std::string, std::string>> benchmark_names(const Records& records) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto* r : records) {
    for (const auto& b : r->benchmarks) {
      bool known = false;
      for (const auto& [n, s] : names) known = known || n == b.name;
      if (!known) names.emplace_back(b.name, b.suite);
    }
  }
  return names;
}

// What a benchmark's plot shows: its target's quantity and unit, else a sibling target's (same
// family, same counter) so the family stays one plot, else the comparison metric in ns.
struct PlotQuantity {
  std::string quantity, unit = "ns";
  double scale = 1.0;
  json target_index;
};

PlotQuantity plot_quantity(const std::string& name, const std::vector<PerfTarget>& targets,
                           const Records& records, const CompareOptions& options) {
  PlotQuantity q;
  q.quantity = std::string(metric_name(options.metric));
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (targets[t].benchmark == name && targets[t].max) {
      q.quantity = targets[t].quantity;
      q.unit = targets[t].unit;
      q.scale = targets[t].scale;
      q.target_index = t;
      return q;
    }
  }
  // wendland-c2/3D is drawn beside cubic/3D in ns/pair.
  for (const auto& t : targets) {
    if (!t.max || benchmark_family(t.benchmark) != benchmark_family(name)) continue;
    bool has_counter = false;
    for (const auto* r : records) {
      const BenchmarkRuns* b = r->find(name);
      has_counter = has_counter || (b && !quantity_samples(*b, t.quantity, 1.0).empty());
    }
    if (has_counter) {
      q.quantity = t.quantity;
      q.unit = t.unit;
      q.scale = t.scale;
      return q;
    }
  }
  return q;
}

json regression_json(const std::string& name, std::size_t record, std::size_t previous,
                     const BenchmarkComparison& c, bool normalised) {
  return {{"benchmark", name}, {"record", record},          {"previous", previous},
          {"ratio", c.ratio},  {"p_value", c.test.p_value}, {"normalised", normalised}};
}

// A point's verdict against the benchmark's previous point, raw and normalised; slower steps are
// added to `regressions` (control benchmarks only when normalised).
json vs_previous_json(const std::string& name, std::size_t previous, std::size_t i,
                      PairComparisons& comparisons, json& regressions) {
  const auto* raw = comparisons.get(previous, i, false);
  const auto* norm = comparisons.get(previous, i, true);
  const BenchmarkComparison* r = raw ? row_for(*raw, name) : nullptr;
  const BenchmarkComparison* n = norm ? row_for(*norm, name) : nullptr;
  if (!r) return json();
  json v = {{"record", previous},          {"ratio", r->ratio},
            {"p_value", r->test.p_value},  {"verdict", verdict_name(r->verdict)},
            {"normalised_ratio", json()},  {"normalised_p_value", json()},
            {"normalised_verdict", json()}};
  if (n && n->normalised) {
    v["normalised_ratio"] = n->ratio;
    v["normalised_p_value"] = n->test.p_value;
    v["normalised_verdict"] = verdict_name(n->verdict);
  }
  if (!r->control && r->verdict == Verdict::slower) {
    regressions.push_back(regression_json(name, i, previous, *r, false));
  }
  if (n && n->normalised && n->verdict == Verdict::slower) {
    regressions.push_back(regression_json(name, i, previous, *n, true));
  }
  return v;
}

// One benchmark's series over the records: median and quartiles, raw and normalised by the
// control time, each point judged against the one before.
json benchmark_json(const std::string& name, const std::string& suite, const Records& records,
                    const std::vector<double>& control, double control_ref, const PlotQuantity& q,
                    PairComparisons& comparisons, json& regressions) {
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
    const auto values = quantity_samples(*b, q.quantity, q.scale);
    if (values.empty()) continue;
    const SampleSummary s = summarize(values);
    json p = {{"record", i}, {"n", s.n}, {"median", s.median}, {"q1", s.q1}, {"q3", s.q3}};
    p["normalised"] = json();
    if (std::isfinite(control[i]) && std::isfinite(control_ref)) {
      const double f = control_ref / control[i];
      p["normalised"] = {{"median", s.median * f}, {"q1", s.q1 * f}, {"q3", s.q3 * f}};
    }
    p["vs_previous"] =
        previous ? vs_previous_json(name, *previous, i, comparisons, regressions) : json();
    previous = i;
    points.push_back(std::move(p));
  }
  return {{"name", name},
          {"suite", suite},
          {"family", benchmark_family(name)},
          {"control", is_control},
          {"quantity", q.quantity},
          {"unit", q.unit},
          {"target", q.target_index},
          {"points", points},
          {"errors", errors}};
}

// Each target's value and verdict per record that has its benchmark, and the latest.
json targets_json(const std::vector<PerfTarget>& targets, const Records& records) {
  json out = json::array();
  for (const auto& t : targets) {
    json series = json::array();
    json latest;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const TargetStatus s = evaluate_target(t, *records[i]);
      if (!s.has_data) continue;
      series.push_back({{"record", i}, {"value", s.value}, {"met", s.met}});
      latest = series.back();
    }
    out.push_back({{"label", t.label},
                   {"benchmark", t.benchmark},
                   {"baseline", t.baseline},
                   {"quantity", t.quantity},
                   {"unit", t.min_speedup ? std::string("x") : t.unit},
                   {"kind", t.max ? "max" : "min_speedup"},
                   {"bound", t.max ? *t.max : *t.min_speedup},
                   {"series", series},
                   {"latest", latest}});
  }
  return out;
}

json skipped_json(const PerfHistory& history) {
  json skipped = json::array();
  for (const auto& s : history.skipped) {
    skipped.push_back({{"file", s.file.filename().string()}, {"reason", s.reason}});
  }
  return skipped;
}

}  // namespace

std::string benchmark_family(const std::string& name) {
  return name.substr(0, name.find('/'));
}

json dashboard_summary(const PerfHistory& history, const std::vector<PerfTarget>& targets,
                       const CompareOptions& options) {
  options.validate();
  const Records records = by_commit_date(history);
  std::vector<double> control(records.size());
  double control_ref = std::numeric_limits<double>::quiet_NaN();
  json records_json = json::array();
  for (std::size_t i = 0; i < records.size(); ++i) {
    control[i] = control_time(*records[i], options.metric);
    if (std::isfinite(control[i])) control_ref = control[i];
    records_json.push_back(record_json(*records[i], i, control[i]));
  }
  PairComparisons comparisons(records, control, options);
  json benchmarks = json::array();
  json regressions = json::array();
  for (const auto& [name, suite] : benchmark_names(records)) {
    const PlotQuantity q = plot_quantity(name, targets, records, options);
    benchmarks.push_back(
        benchmark_json(name, suite, records, control, control_ref, q, comparisons, regressions));
  }
  return {{"schema", "shockbench-perf-summary"},
          {"version", 1},
          {"options",
           {{"threshold", options.threshold},
            {"alpha", options.alpha},
            {"metric", metric_name(options.metric)}}},
          {"skipped", skipped_json(history)},
          {"records", records_json},
          {"control_reference_ns", finite_or_null(control_ref)},
          {"benchmarks", benchmarks},
          {"targets", targets_json(targets, records)},
          {"regressions", regressions}};
}

}  // namespace shockbench::perf
