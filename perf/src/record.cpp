#include <fstream>
#include <set>
#include <sstream>

#include <shockbench/perf/record.hpp>

namespace shockbench::perf {
namespace {

using nlohmann::json;

// Fields of a Google Benchmark entry that are not user counters.
const std::set<std::string>& google_fields() {
  static const std::set<std::string> fields{"name",
                                            "family_index",
                                            "per_family_instance_index",
                                            "run_name",
                                            "run_type",
                                            "repetitions",
                                            "repetition_index",
                                            "threads",
                                            "iterations",
                                            "real_time",
                                            "cpu_time",
                                            "time_unit",
                                            "aggregate_name",
                                            "aggregate_unit",
                                            "error_occurred",
                                            "error_message",
                                            "label",
                                            "big_o",
                                            "rms",
                                            "complexity_n"};
  return fields;
}

double ns_per(const std::string& unit, const std::string& where) {
  if (unit == "ns") return 1.0;
  if (unit == "us") return 1e3;
  if (unit == "ms") return 1e6;
  if (unit == "s") return 1e9;
  throw PerfRecordError(where + ": time_unit '" + unit + "' is not one of ns, us, ms, s");
}

const json& member(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) throw PerfRecordError(where + " is not a JSON object");
  const auto it = object.find(key);
  if (it == object.end()) throw PerfRecordError(where + ": no \"" + key + "\"");
  return *it;
}

std::string string_member(const json& object, const char* key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_string()) throw PerfRecordError(where + ": \"" + key + "\" is not a string");
  return v.get<std::string>();
}

double number_member(const json& object, const char* key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_number()) throw PerfRecordError(where + ": \"" + key + "\" is not a number");
  return v.get<double>();
}

std::string optional_string(const json& object, const char* key) {
  const auto it = object.find(key);
  return (it != object.end() && it->is_string()) ? it->get<std::string>() : std::string();
}

}  // namespace

const BenchmarkRuns* PerfRecord::find(std::string_view name) const {
  for (const auto& b : benchmarks) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

std::vector<BenchmarkRuns> benchmarks_from_google_json(const json& google_benchmark,
                                                       std::string_view suite) {
  const std::string top = "suite " + std::string(suite);
  const json& list = member(google_benchmark, "benchmarks", top);
  if (!list.is_array()) throw PerfRecordError(top + ": \"benchmarks\" is not an array");
  std::vector<BenchmarkRuns> out;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    const std::string where = top + " benchmarks[" + std::to_string(i) + "]";
    if (!e.is_object()) throw PerfRecordError(where + " is not a JSON object");
    const std::string run_type = optional_string(e, "run_type");
    if (run_type == "aggregate") continue;
    std::string name = optional_string(e, "run_name");
    if (name.empty()) name = string_member(e, "name", where);
    auto [it, inserted] = index.try_emplace(name, out.size());
    if (inserted) {
      out.push_back({});
      out.back().suite = std::string(suite);
      out.back().name = name;
    }
    BenchmarkRuns& b = out[it->second];
    if (e.value("error_occurred", false)) {
      b.error = optional_string(e, "error_message");
      if (b.error.empty()) b.error = "error_occurred";
      continue;
    }
    const double scale = ns_per(string_member(e, "time_unit", where), where);
    b.real_time_ns.push_back(number_member(e, "real_time", where) * scale);
    b.cpu_time_ns.push_back(number_member(e, "cpu_time", where) * scale);
    for (const auto& [key, value] : e.items()) {
      if (google_fields().count(key) || !value.is_number()) continue;
      b.counters[key].push_back(value.get<double>());
    }
  }
  return out;
}

namespace {

PerfRecord parse_record(const json& j) {
  if (!j.is_object()) throw PerfRecordError("not a ShockBench performance record (not an object)");
  const auto marker = j.find(perf_record_marker);
  if (marker == j.end()) {
    throw PerfRecordError(std::string("not a ShockBench performance record (no \"")
                          + perf_record_marker + "\" marker)");
  }
  if (!marker->is_number_integer()) {
    throw PerfRecordError(std::string("\"") + perf_record_marker + "\" is not an integer");
  }
  const int schema = marker->get<int>();
  if (schema < 1 || schema > perf_record_schema) {
    throw PerfRecordError("schema version " + std::to_string(schema) + " (this program reads "
                          + std::to_string(perf_record_schema) + ")");
  }
  PerfRecord r;
  r.recorded_at = string_member(j, "recorded_at", "record");
  const json& context = member(j, "context", "record");
  if (!context.is_object()) throw PerfRecordError("\"context\" is not an object");
  // The context fields the tools read must have their types, so nothing downstream trips on them.
  const auto check = [&](const char* key, bool (json::*is_type)() const noexcept,
                         const char* type) {
    const auto it = context.find(key);
    if (it != context.end() && !it->is_null() && !((*it).*is_type)()) {
      throw PerfRecordError(std::string("context: \"") + key + "\" is not " + type);
    }
  };
  check("git_commit", &json::is_string, "a string");
  check("git_commit_date", &json::is_string, "a string");
  check("git_commit_time", &json::is_number, "a number");
  check("git_dirty", &json::is_boolean, "a boolean");
  check("cpu_model", &json::is_string, "a string");
  r.context = context;
  r.commit = optional_string(context, "git_commit");
  if (r.commit.empty()) r.commit = "unknown";
  r.commit_date = optional_string(context, "git_commit_date");
  const json& suites = member(j, "suites", "record");
  if (!suites.is_array()) throw PerfRecordError("\"suites\" is not an array");
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const json& s = suites[i];
    const std::string where = "suites[" + std::to_string(i) + "]";
    const std::string suite = string_member(s, "suite", where);
    const auto gb = s.find("google_benchmark");
    const int status = s.value("exit_status", 0);
    if (gb == s.end() || gb->is_null() || status != 0) {
      r.failed_suites.push_back(suite);
      if (gb == s.end() || gb->is_null()) continue;
    }
    for (auto& b : benchmarks_from_google_json(*gb, suite)) {
      if (r.find(b.name)) b.name = suite + ":" + b.name;  // same name in two suites
      r.benchmarks.push_back(std::move(b));
    }
  }
  return r;
}

}  // namespace

PerfRecord perf_record_from_json(const json& j) {
  try {
    return parse_record(j);
  } catch (const json::exception& e) {  // a field of the wrong type deep inside
    throw PerfRecordError(std::string("malformed record (") + e.what() + ")");
  }
}

PerfRecord read_perf_record(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw PerfRecordError("cannot open");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) throw PerfRecordError("empty file");
  json j;
  try {
    j = json::parse(s);
  } catch (const json::exception& e) {  // a syntax error, or a number beyond double's range
    throw PerfRecordError(std::string("not valid JSON (") + e.what() + ")");
  }
  PerfRecord r = perf_record_from_json(j);
  r.file = file;
  return r;
}

}  // namespace shockbench::perf
