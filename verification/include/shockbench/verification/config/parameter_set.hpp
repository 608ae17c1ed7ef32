#pragma once
// Run parameters as "Section:key" -> value, read from YAML (case files, variants) and overridden
// from the command line with --set Section:key=value.
//
// The code that reads a parameter declares its type and allowed range at the point of reading
// (as ExactPack's solvers declare theirs), so the schema is never a second list to keep in step.
// After all readers ran, check_all_used() turns every key nobody asked for into an error that
// names the file, the key and the keys that are allowed in its section. Every error is a
// ParameterError: one line naming the source file (or "--set"), the key and the allowed range.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shockbench::verification {

struct ParameterError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Range {
  double min = -1e308;
  double max = 1e308;
  bool min_open = false;  // true: value must be > min (not >=)
  bool max_open = false;
  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range above(double lo) { return {lo, 1e308, true, false}; }
  bool contains(double v) const;
  std::string describe() const;  // e.g. "(0, 1)", "> 1", ">= 0"
};

class ParameterSet {
 public:
  // Flattens a YAML mapping of sections (mappings of scalars or scalar lists). `source` names the
  // file in error messages. Throws ParameterError for malformed YAML or a non-mapping layout.
  static ParameterSet from_yaml(std::string_view text, std::string source);

  // Adds or replaces keys of `other` (a variant over a case: later wins); sources are kept.
  void merge(const ParameterSet& other);
  // "Section:key=value" from the command line. Whether the key exists is checked by
  // check_all_used(), after every reader has declared its keys.
  void set_override(std::string_view assignment);
  // Sets a value directly (program defaults, --resolution etc.).
  void set(const std::string& section, const std::string& key, std::string value,
           std::string source);

  bool has(const std::string& section, const std::string& key) const;
  // The keys present in a section (from files, --set or defaults), sorted.
  std::vector<std::string> keys(const std::string& section) const;
  // Where a key's value came from (a file name, "--set" or "default"); empty if absent.
  std::string source_of(const std::string& section, const std::string& key) const;

  // Typed readers: mark the key as used and as allowed; `fallback` is used (and recorded) when
  // the key is absent; without a fallback the key is required.
  double number(const std::string& section, const std::string& key, Range range,
                std::optional<double> fallback = std::nullopt);
  long long integer(const std::string& section, const std::string& key, Range range,
                    std::optional<long long> fallback = std::nullopt);
  bool flag(const std::string& section, const std::string& key,
            std::optional<bool> fallback = std::nullopt);
  std::string choice(const std::string& section, const std::string& key,
                     const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt);
  std::string text(const std::string& section, const std::string& key,
                   std::optional<std::string> fallback = std::nullopt);
  std::vector<double> numbers(const std::string& section, const std::string& key, Range range,
                              std::optional<std::vector<double>> fallback = std::nullopt);

  // Declares a key as allowed without reading it (read elsewhere, e.g. by another component).
  void allow(const std::string& section, const std::string& key);
  // Every key that was never read or allowed is an error naming its source and the allowed keys.
  void check_all_used() const;

  // The resolved configuration, sorted by "Section:key", for echoing into every output.
  std::vector<std::pair<std::string, std::string>> resolved() const;
  // Stable hash of resolved() (FNV-1a, hex), for --resume.
  std::string hash() const;

 private:
  struct Entry {
    std::string value;  // scalar text, or "[a, b, c]" for lists
    std::vector<std::string> list;
    bool is_list = false;
    std::string source;
  };
  const Entry* find(const std::string& section, const std::string& key) const;
  [[noreturn]] void fail(const Entry* entry, const std::string& section, const std::string& key,
                         const std::string& problem) const;
  void record(const std::string& section, const std::string& key);

  std::map<std::string, Entry> entries_;                  // "Section:key"
  std::set<std::string> used_;                            // "Section:key"
  std::map<std::string, std::set<std::string>> allowed_;  // section -> keys
};

}  // namespace shockbench::verification
