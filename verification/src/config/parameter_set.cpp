#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/config/text_hash.hpp>
#include <shockbench/verification/config/text_input.hpp>

namespace shockbench::verification {
namespace {

std::string join(const std::vector<std::string>& xs) {
  std::string out;
  for (const auto& x : xs) {
    if (!out.empty()) out += ", ";
    out += x;
  }
  return out;
}

// Appending instead of "[" + s + "]" also sidesteps GCC 12's false -Wrestrict on operator+.
std::string bracketed(const std::vector<std::string>& xs) {
  std::string out = "[";
  out += join(xs);
  out += "]";
  return out;
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_min = min > -1e308, has_max = max < 1e308;
  std::ostringstream s;
  if (has_min && has_max) {
    s << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
  } else if (has_min) {
    s << (min_open ? "> " : ">= ") << min;
  } else if (has_max) {
    s << (max_open ? "< " : "<= ") << max;
  } else {
    s << "any finite number";
  }
  return s.str();
}

namespace {

// A key must be a plain name: YAML also allows a map or a list as a key ("? [a, b]: 1").
std::string key_name(const YAML::Node& key, const std::string& source, const std::string& where) {
  if (!key.IsScalar())
    throw ParameterError(source + ": a key " + where + "is not a name (a map or list as a key)");
  return key.as<std::string>();
}

}  // namespace

ParameterSet ParameterSet::from_yaml(std::string_view text, std::string source) {
  ParameterSet set;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ParameterError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) return set;
  if (!root.IsMap()) throw ParameterError(source + ": must be a mapping of sections");
  for (const auto& section : root) {
    const std::string name = key_name(section.first, source, "");
    if (!section.second.IsMap()) {
      throw ParameterError(source + ": section '" + name + "' must be a mapping of keys");
    }
    for (const auto& item : section.second) {
      const std::string key = key_name(item.first, source, "in section '" + name + "' ");
      Entry e;
      e.source = source;
      if (item.second.IsSequence()) {
        e.is_list = true;
        for (const auto& v : item.second) {
          if (!v.IsScalar()) {
            throw ParameterError(source + ": " + name + ":" + key + " must be a list of scalars");
          }
          e.list.push_back(v.as<std::string>());
        }
        e.value = bracketed(e.list);
      } else if (item.second.IsScalar()) {
        e.value = item.second.as<std::string>();
      } else {
        throw ParameterError(source + ": " + name + ":" + key + " must be a scalar or a list");
      }
      set.entries_[name + ":" + key] = std::move(e);
    }
  }
  return set;
}

void ParameterSet::merge(const ParameterSet& other) {
  for (const auto& [k, e] : other.entries_) entries_[k] = e;
}

void ParameterSet::set(const std::string& section, const std::string& key, std::string value,
                       std::string source) {
  Entry e;
  e.value = std::move(value);
  e.source = std::move(source);
  if (!e.value.empty() && e.value.front() == '[' && e.value.back() == ']') {
    e.is_list = true;
    std::stringstream s(e.value.substr(1, e.value.size() - 2));
    for (std::string item; std::getline(s, item, ',');) {
      const auto a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
      if (a != std::string::npos) e.list.push_back(item.substr(a, b - a + 1));
    }
  }
  entries_[section + ":" + key] = std::move(e);
}

void ParameterSet::set_override(std::string_view assignment) {
  const std::string a(assignment);
  const auto colon = a.find(':'), equals = a.find('=');
  if (colon == std::string::npos || equals == std::string::npos || colon > equals || colon == 0
      || equals == colon + 1) {
    throw ParameterError("--set: '" + a + "' must have the form Section:key=value");
  }
  const std::string section = a.substr(0, colon), key = a.substr(colon + 1, equals - colon - 1);
  // A key absent from the files may still be valid (it has a default): check_all_used() decides
  // once every reader has declared its keys.
  set(section, key, a.substr(equals + 1), "--set");
}

bool ParameterSet::has(const std::string& section, const std::string& key) const {
  return entries_.count(section + ":" + key) != 0;
}

std::vector<std::string> ParameterSet::keys(const std::string& section) const {
  std::vector<std::string> out;
  const std::string prefix = section + ":";
  for (auto it = entries_.lower_bound(prefix); it != entries_.end(); ++it) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) break;
    out.push_back(it->first.substr(prefix.size()));
  }
  return out;
}

std::string ParameterSet::source_of(const std::string& section, const std::string& key) const {
  const Entry* e = find(section, key);
  return e ? e->source : std::string();
}

const ParameterSet::Entry* ParameterSet::find(const std::string& section,
                                              const std::string& key) const {
  const auto it = entries_.find(section + ":" + key);
  return it == entries_.end() ? nullptr : &it->second;
}

void ParameterSet::fail(const Entry* entry, const std::string& section, const std::string& key,
                        const std::string& problem) const {
  const std::string where = entry ? entry->source : std::string("configuration");
  throw ParameterError(where + ": " + section + ":" + key + " " + problem);
}

void ParameterSet::record(const std::string& section, const std::string& key) {
  used_.insert(section + ":" + key);
  allowed_[section].insert(key);
}

void ParameterSet::allow(const std::string& section, const std::string& key) {
  record(section, key);
}

double ParameterSet::number(const std::string& section, const std::string& key, Range range,
                            std::optional<double> fallback) {
  record(section, key);
  const Entry* e = find(section, key);
  if (!e) {
    if (!fallback) fail(nullptr, section, key, "is missing (allowed: " + range.describe() + ")");
    set(section, key, exact_text(*fallback), "default");
    return *fallback;
  }
  double v = 0.0;
  try {
    if (e->is_list) throw std::invalid_argument("list");
    v = parse_number(e->value, "value");
  } catch (const std::invalid_argument&) {
    fail(e, section, key,
         "= '" + e->value + "' is not a number (allowed: " + range.describe() + ")");
  }
  if (!range.contains(v)) {
    fail(e, section, key, "= " + e->value + " is out of range (allowed: " + range.describe() + ")");
  }
  return v;
}

long long ParameterSet::integer(const std::string& section, const std::string& key, Range range,
                                std::optional<long long> fallback) {
  const Entry* e = find(section, key);
  const double v = number(section, key, range,
                          fallback ? std::optional<double>(double(*fallback)) : std::nullopt);
  if (v != std::floor(v) || std::abs(v) > 9.0e15) {
    fail(e, section, key, "= " + (e ? e->value : exact_text(v)) + " must be a whole number");
  }
  return static_cast<long long>(v);
}

bool ParameterSet::flag(const std::string& section, const std::string& key,
                        std::optional<bool> fallback) {
  record(section, key);
  const Entry* e = find(section, key);
  if (!e) {
    if (!fallback) fail(nullptr, section, key, "is missing (allowed: true, false)");
    set(section, key, *fallback ? "true" : "false", "default");
    return *fallback;
  }
  if (e->value == "true" || e->value == "on" || e->value == "yes") return true;
  if (e->value == "false" || e->value == "off" || e->value == "no") return false;
  fail(e, section, key, "= '" + e->value + "' is not allowed (allowed: true, false)");
}

std::string ParameterSet::choice(const std::string& section, const std::string& key,
                                 const std::vector<std::string>& allowed,
                                 std::optional<std::string> fallback) {
  record(section, key);
  const Entry* e = find(section, key);
  if (!e) {
    if (!fallback) fail(nullptr, section, key, "is missing (allowed: " + join(allowed) + ")");
    set(section, key, *fallback, "default");
    return *fallback;
  }
  if (std::find(allowed.begin(), allowed.end(), e->value) == allowed.end()) {
    fail(e, section, key, "= '" + e->value + "' is not allowed (allowed: " + join(allowed) + ")");
  }
  return e->value;
}

std::string ParameterSet::text(const std::string& section, const std::string& key,
                               std::optional<std::string> fallback) {
  record(section, key);
  const Entry* e = find(section, key);
  if (!e) {
    if (!fallback) fail(nullptr, section, key, "is missing");
    set(section, key, *fallback, "default");
    return *fallback;
  }
  return e->value;
}

std::vector<double> ParameterSet::numbers(const std::string& section, const std::string& key,
                                          Range range,
                                          std::optional<std::vector<double>> fallback) {
  record(section, key);
  const Entry* e = find(section, key);
  if (!e) {
    if (!fallback)
      fail(nullptr, section, key, "is missing (a list of numbers " + range.describe() + ")");
    std::vector<std::string> items;
    for (double v : *fallback) items.push_back(exact_text(v));
    set(section, key, bracketed(items), "default");
    return *fallback;
  }
  const std::vector<std::string> items = e->is_list ? e->list : std::vector<std::string>{e->value};
  std::vector<double> out;
  for (const auto& item : items) {
    double v = 0.0;
    try {
      v = parse_number(item, "value");
    } catch (const std::invalid_argument&) {
      fail(e, section, key, "holds '" + item + "', not a number");
    }
    if (!range.contains(v)) {
      fail(e, section, key, "holds " + item + ", out of range (allowed: " + range.describe() + ")");
    }
    out.push_back(v);
  }
  return out;
}

void ParameterSet::check_all_used() const {
  for (const auto& [name, e] : entries_) {
    if (used_.count(name)) continue;
    const auto colon = name.find(':');
    const std::string section = name.substr(0, colon);
    const auto it = allowed_.find(section);
    std::string allowed = "none: unknown section";
    if (it != allowed_.end()) {
      allowed = join(std::vector<std::string>(it->second.begin(), it->second.end()));
    }
    throw ParameterError(e.source + ": unknown key " + name + " (allowed in " + section + ": "
                         + allowed + ")");
  }
}

std::vector<std::pair<std::string, std::string>> ParameterSet::resolved() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, e] : entries_) out.emplace_back(k, e.value);
  return out;
}

std::string ParameterSet::hash() const {
  std::string text;
  for (const auto& [k, v] : resolved()) text += k + "=" + v + "\n";
  return fnv1a_hex(text);
}

}  // namespace shockbench::verification
