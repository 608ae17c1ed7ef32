#include <algorithm>
#include <cmath>
#include <cstdio>

#include <shockbench/perf/compare_report.hpp>

namespace shockbench::perf {
namespace {

std::string printf_string(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string short_commit(const std::string& commit) {
  return commit == "unknown" ? commit : commit.substr(0, 10);
}

std::string value_text(double v, bool normalised) {
  return normalised ? printf_string("%.4g", v) : format_duration_ns(v);
}

std::string pad(const std::string& s, std::size_t width, bool right) {
  if (s.size() >= width) return s;
  const std::string fill(width - s.size(), ' ');
  return right ? fill + s : s + fill;
}

nlohmann::json summary_json(const SampleSummary& s) {
  return {{"n", s.n}, {"median", s.median}, {"q1", s.q1}, {"q3", s.q3}};
}

std::string describe(const PerfRecord& r) {
  std::string s = r.file.empty() ? std::string("(in memory)") : r.file.string();
  s += " (commit " + short_commit(r.commit);
  if (r.context.value("git_dirty", false)) s += " + uncommitted changes";
  if (!r.commit_date.empty()) s += ", " + r.commit_date;
  s += ", recorded " + r.recorded_at + ")";
  return s;
}

}  // namespace

std::string format_duration_ns(double ns) {
  if (!std::isfinite(ns)) return "n/a";
  const double a = std::abs(ns);
  if (a < 1e3) return printf_string("%.3g ns", ns);
  if (a < 1e6) return printf_string("%.3g us", ns / 1e3);
  if (a < 1e9) return printf_string("%.3g ms", ns / 1e6);
  return printf_string("%.3g s", ns / 1e9);
}

std::string comparison_text(const PerfComparison& c, const PerfRecord& base,
                            const PerfRecord& next) {
  const auto& o = c.options;
  std::string out;
  out += "base: " + describe(base) + "\n";
  out += "new:  " + describe(next) + "\n";
  out += "metric " + std::string(metric_name(o.metric)) + " per iteration, "
         + (o.normalised ? "normalised by each record's control time" : "raw (not normalised)")
         + "; verdict: |median ratio - 1| > " + printf_string("%g", 100 * o.threshold)
         + "% and two-sided Mann-Whitney p < " + printf_string("%g", o.alpha) + "\n\n";
  std::size_t width = 9;
  for (const auto& r : c.rows) width = std::max(width, r.name.size() + (r.control ? 10 : 0));
  out += pad("benchmark", width, false) + "  " + pad("base median", 12, true) + "  "
         + pad("new median", 12, true) + "  " + pad("ratio", 7, true) + "  "
         + pad("p-value", 8, true) + "  verdict\n";
  bool few = false;
  for (const auto& r : c.rows) {
    std::string notes;
    if (!r.enough_repetitions) {
      notes += " (too few repetitions for p < alpha)";
      few = true;
    }
    out += pad(r.name + (r.control ? " (control)" : ""), width, false) + "  "
           + pad(value_text(r.base.median, r.normalised), 12, true) + "  "
           + pad(value_text(r.next.median, r.normalised), 12, true) + "  "
           + pad(printf_string("%.3f", r.ratio), 7, true) + "  "
           + pad(printf_string("%.4f", r.test.p_value), 8, true) + "  "
           + std::string(verdict_name(r.verdict)) + notes + "\n";
  }
  out += "\n";
  for (const auto& f : c.failed) out += "failed: " + f + "\n";
  for (const auto& s : base.failed_suites) out += "failed suite in base: " + s + "\n";
  for (const auto& s : next.failed_suites) out += "failed suite in new: " + s + "\n";
  for (const auto& n : c.only_in_base) out += "only in base: " + n + "\n";
  for (const auto& n : c.only_in_next) out += "only in new: " + n + "\n";
  if (few) out += "note: the U test needs at least 4 repetitions on each side to reach p < 0.05\n";
  const std::size_t compared =
      c.count(Verdict::slower) + c.count(Verdict::faster) + c.count(Verdict::unchanged);
  out += "summary: " + std::to_string(c.count(Verdict::slower)) + " slower, "
         + std::to_string(c.count(Verdict::faster)) + " faster, "
         + std::to_string(c.count(Verdict::unchanged)) + " unchanged of " + std::to_string(compared)
         + " compared";
  if (c.base_control_ns > 0 && c.next_control_ns > 0) {
    out +=
        "; control time new/base " + printf_string("%.3f", c.next_control_ns / c.base_control_ns);
  }
  out += c.has_regression() ? "; REGRESSION\n" : "; no regression\n";
  return out;
}

nlohmann::json record_identity(const PerfRecord& r, double control_ns) {
  nlohmann::json j = {{"file", r.file.string()},
                      {"commit", r.commit},
                      {"commit_date", r.commit_date},
                      {"recorded_at", r.recorded_at},
                      {"dirty", r.context.value("git_dirty", false)}};
  j["control_ns"] = std::isfinite(control_ns) ? nlohmann::json(control_ns) : nlohmann::json();
  return j;
}

nlohmann::json comparison_json(const PerfComparison& c, const PerfRecord& base,
                               const PerfRecord& next) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : c.rows) {
    rows.push_back({{"name", r.name},
                    {"suite", r.suite},
                    {"control", r.control},
                    {"normalised", r.normalised},
                    {"base", summary_json(r.base)},
                    {"new", summary_json(r.next)},
                    {"ratio", r.ratio},
                    {"u1", r.test.u1},
                    {"p_value", r.test.p_value},
                    {"exact", r.test.exact},
                    {"enough_repetitions", r.enough_repetitions},
                    {"verdict", verdict_name(r.verdict)}});
  }
  return {{"base", record_identity(base, c.base_control_ns)},
          {"new", record_identity(next, c.next_control_ns)},
          {"options",
           {{"threshold", c.options.threshold},
            {"alpha", c.options.alpha},
            {"metric", metric_name(c.options.metric)},
            {"normalised", c.options.normalised}}},
          {"benchmarks", rows},
          {"only_in_base", c.only_in_base},
          {"only_in_new", c.only_in_next},
          {"failed", c.failed},
          {"summary",
           {{"slower", c.count(Verdict::slower)},
            {"faster", c.count(Verdict::faster)},
            {"unchanged", c.count(Verdict::unchanged)},
            {"regression", c.has_regression()}}}};
}

}  // namespace shockbench::perf
