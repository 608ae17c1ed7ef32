#include "problems/case_keys.hpp"

namespace shockbench::verification {

std::string dim_key(const std::string& base, int dim) {
  return base + "_" + std::to_string(dim) + "d";
}

std::string key_for_dim(const ParameterSet& p, const std::string& section, const std::string& key,
                        int dim) {
  const std::string specific = dim_key(key, dim);
  const bool general_from_command_line =
      p.source_of(section, key) == "--set" && p.source_of(section, specific) != "--set";
  return p.has(section, specific) && !general_from_command_line ? specific : key;
}

double per_dim_number(ParameterSet& p, const std::string& section, const std::string& key, int dim,
                      Range range) {
  return p.number(section, key_for_dim(p, section, key, dim), range);
}

std::string per_dim_choice(ParameterSet& p, const std::string& section, const std::string& key,
                           int dim, const std::vector<std::string>& allowed,
                           const std::string& fallback) {
  const std::string general = p.choice(section, key, allowed, fallback);
  const std::string chosen = key_for_dim(p, section, key, dim);
  return chosen == key ? general : p.choice(section, chosen, allowed, fallback);
}

}  // namespace shockbench::verification
