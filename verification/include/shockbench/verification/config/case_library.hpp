#pragma once
// The benchmark cases and method variants a run can name: the files compiled into the program
// (verification/cases/*.yaml, verification/variants.yaml), or those of a folder given with
// --cases DIR (DIR/*.yaml cases, and DIR/variants.yaml if present).

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

class CaseLibrary {
 public:
  static CaseLibrary embedded();
  // Throws ParameterError naming the folder if it holds no case file.
  static CaseLibrary from_directory(const std::filesystem::path& dir);

  std::vector<std::string> case_names() const;
  std::vector<std::string> variant_names() const;
  // Throws ParameterError naming the unknown case or variant and listing the known ones.
  ParameterSet case_parameters(std::string_view name) const;
  ParameterSet variant_parameters(std::string_view name) const;
  std::string variant_description(std::string_view name) const;

 private:
  struct Text {
    std::string source;  // shown in error messages, e.g. "cases/sod.yaml"
    std::string contents;
  };
  std::map<std::string, Text> cases_;
  Text variants_;
};

}  // namespace shockbench::verification
