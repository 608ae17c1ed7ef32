#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/config/embedded_files.hpp>

namespace shockbench::verification {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : std::string(", ")) + n;
  return out;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ParameterError(path.string() + ": cannot open");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The YAML node of one variant, as a document of sections.
YAML::Node variant_node(const std::string& source, const std::string& contents,
                        std::string_view name) {
  YAML::Node root;
  try {
    root = YAML::Load(contents);
  } catch (const YAML::Exception& e) {
    throw ParameterError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw ParameterError(source + ": must map variant names to their sections");
  const YAML::Node node = root[std::string(name)];
  if (!node) {
    std::vector<std::string> names;
    for (const auto& item : root)
      if (item.first.IsScalar()) names.push_back(item.first.as<std::string>());
    throw ParameterError("variant '" + std::string(name) + "' is unknown (allowed: " + join(names)
                         + ")");
  }
  return node;
}

}  // namespace

CaseLibrary CaseLibrary::embedded() {
  CaseLibrary library;
  for (const auto& file : embedded_files()) {
    const std::string name(file.name);
    if (name.rfind("cases/", 0) == 0 && name.size() > 11
        && name.substr(name.size() - 5) == ".yaml") {
      library.cases_[name.substr(6, name.size() - 11)] = {name, std::string(file.contents)};
    } else if (name == "variants.yaml") {
      library.variants_ = {name, std::string(file.contents)};
    }
  }
  return library;
}

CaseLibrary CaseLibrary::from_directory(const std::filesystem::path& dir) {
  CaseLibrary library = embedded();  // variants stay the embedded ones unless DIR has its own
  library.cases_.clear();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const auto& path = entry.path();
    if (path.extension() != ".yaml") continue;
    if (path.filename() == "variants.yaml") {
      library.variants_ = {path.string(), read_text(path)};
    } else if (path.filename() != "gates.yaml") {
      library.cases_[path.stem().string()] = {path.string(), read_text(path)};
    }
  }
  if (ec) throw ParameterError("--cases " + dir.string() + ": " + ec.message());
  if (library.cases_.empty()) {
    throw ParameterError("--cases " + dir.string() + ": holds no case file (*.yaml)");
  }
  return library;
}

std::vector<std::string> CaseLibrary::case_names() const {
  std::vector<std::string> names;
  for (const auto& [name, text] : cases_) names.push_back(name);
  return names;
}

std::vector<std::string> CaseLibrary::variant_names() const {
  std::vector<std::string> names;
  const YAML::Node root = YAML::Load(variants_.contents);
  for (const auto& item : root)
    if (item.first.IsScalar()) names.push_back(item.first.as<std::string>());
  return names;
}

ParameterSet CaseLibrary::case_parameters(std::string_view name) const {
  const auto it = cases_.find(std::string(name));
  if (it == cases_.end()) {
    throw ParameterError("case '" + std::string(name)
                         + "' is unknown (allowed: " + join(case_names()) + ")");
  }
  return ParameterSet::from_yaml(it->second.contents, it->second.source);
}

ParameterSet CaseLibrary::variant_parameters(std::string_view name) const {
  const YAML::Node node = variant_node(variants_.source, variants_.contents, name);
  YAML::Emitter out;
  out << node;
  return ParameterSet::from_yaml(out.c_str(),
                                 variants_.source + " (variant " + std::string(name) + ")");
}

std::string CaseLibrary::variant_description(std::string_view name) const {
  const YAML::Node node = variant_node(variants_.source, variants_.contents, name);
  if (node["Variant"] && node["Variant"]["description"]) {
    return node["Variant"]["description"].as<std::string>();
  }
  return {};
}

}  // namespace shockbench::verification
