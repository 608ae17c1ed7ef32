#include "run/restart_point.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <stdexcept>

#include <shockbench/solver/stepping/conservation_log.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;

const sv::AttributeValue* find(const sv::AttributeList& list, const std::string& key) {
  for (const auto& [k, v] : list) {
    if (k == key) return &v;
  }
  return nullptr;
}

double number(const sv::AttributeGroup& g, const std::string& key, const std::string& file) {
  const sv::AttributeValue* v = find(g.attributes, key);
  if (v != nullptr) {
    if (const double* d = std::get_if<double>(v)) return *d;
  }
  throw std::runtime_error(file + ": /" + g.name + " " + key + " is missing or not a number");
}

template <int Dim>
void add_totals(sv::AttributeList& a, const std::string& prefix,
                const sv::ConservedTotals<Dim>& t) {
  a.emplace_back(prefix + "Mass", t.mass);
  for (int k = 0; k < Dim; ++k)
    a.emplace_back(prefix + "Momentum" + std::to_string(k), t.momentum[k]);
  a.emplace_back(prefix + "Kinetic", t.kinetic);
  a.emplace_back(prefix + "Thermal", t.thermal);
}

template <int Dim>
sv::ConservedTotals<Dim> totals(const sv::AttributeGroup& g, const std::string& prefix,
                                const std::string& file) {
  sv::ConservedTotals<Dim> t;
  t.mass = number(g, prefix + "Mass", file);
  for (int k = 0; k < Dim; ++k)
    t.momentum[k] = number(g, prefix + "Momentum" + std::to_string(k), file);
  t.kinetic = number(g, prefix + "Kinetic", file);
  t.thermal = number(g, prefix + "Thermal", file);
  return t;
}

template <int Dim>
RunRecord<Dim> read_record(const sv::AttributeGroup& g, const std::string& file) {
  RunRecord<Dim> r;
  const sv::AttributeValue* hash = find(g.attributes, "ConfigurationHash");
  if (hash == nullptr || !std::holds_alternative<std::string>(*hash))
    throw std::runtime_error(file + ": /" + g.name + " ConfigurationHash is missing");
  r.configuration_hash = std::get<std::string>(*hash);
  r.particle_steps = number(g, "ParticleSteps", file);
  r.log_initial = totals<Dim>(g, "LogInitial", file);
  r.regularization_start.mass = number(g, "RegularizationStartMass", file);
  for (int k = 0; k < Dim; ++k)
    r.regularization_start.momentum[k] =
        number(g, "RegularizationStartMomentum" + std::to_string(k), file);
  r.regularization_start.energy = number(g, "RegularizationStartEnergy", file);
  return r;
}

template <int Dim>
const sv::AttributeGroup* group_of(const sv::SnapshotMetadata<Dim>& m, const std::string& name) {
  for (const auto& g : m.extra_groups) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

// snapshot_<k>.h5 files of the folder by index, highest first.
std::map<int, std::filesystem::path, std::greater<>> snapshot_files(
    const std::filesystem::path& folder) {
  std::map<int, std::filesystem::path, std::greater<>> files;
  static const std::regex name("snapshot_([0-9]{4,9})\\.h5");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (entry.is_regular_file(ec) && std::regex_match(file, m, name)) {
      files.emplace(std::stoi(m[1].str()), entry.path());
    }
  }
  return files;
}

}  // namespace

template <int Dim>
sv::AttributeGroup run_record_group(const RunRecord<Dim>& record) {
  sv::AttributeGroup g;
  g.name = run_record_group_name;
  sv::AttributeList& a = g.attributes;
  a.emplace_back("ConfigurationHash", record.configuration_hash);
  a.emplace_back("ParticleSteps", record.particle_steps);
  add_totals<Dim>(a, "LogInitial", record.log_initial);
  a.emplace_back("RegularizationStartMass", record.regularization_start.mass);
  for (int k = 0; k < Dim; ++k)
    a.emplace_back("RegularizationStartMomentum" + std::to_string(k),
                   record.regularization_start.momentum[k]);
  a.emplace_back("RegularizationStartEnergy", record.regularization_start.energy);
  return g;
}

template <int Dim>
RestartPoint<Dim> find_restart_point(const std::filesystem::path& folder,
                                     const std::string& configuration_hash, int last_index) {
  if (!std::filesystem::is_directory(folder))
    throw ParameterError("--restart: " + folder.string() + " does not exist: nothing to restart");
  const auto files = snapshot_files(folder);
  RestartPoint<Dim> point;
  bool found = false;
  for (const auto& [index, file] : files) {
    if (index > last_index) continue;
    try {
      point.snapshot = sv::read_snapshot<Dim>(file);
      const sv::AttributeGroup* g = group_of(point.snapshot.metadata, run_record_group_name);
      if (g == nullptr) throw std::runtime_error(file.string() + " has no /RunRecord");
      point.record = read_record<Dim>(*g, file.string());
      point.state = sv::restart_state(point.snapshot.metadata);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "shockbench run: --restart passes over %s (%s)\n",
                   file.filename().c_str(), e.what());
      continue;
    }
    point.file = file;
    point.index = index;
    found = true;
    break;
  }
  if (!found)
    throw ParameterError("--restart: " + folder.string()
                         + " holds no complete snapshot to restart from");
  if (point.record.configuration_hash != configuration_hash)
    throw ParameterError("--restart: " + point.file.string() + " was written by configuration "
                         + point.record.configuration_hash + ", this command line makes "
                         + configuration_hash
                         + " (another case file, variant or --set): restart with the same "
                           "command line, or run into another --out");
  point.regularizer = group_of(point.snapshot.metadata, "Regularizer");
  const auto log = folder / "conservation.csv";
  try {
    point.log_rows = sv::ConservationLog<Dim>::rows_through(log, point.snapshot.metadata.step);
  } catch (const std::runtime_error& e) {
    throw ParameterError(std::string("--restart: ") + e.what());
  }
  // The series lists every snapshot up to the restart point, as the interrupted run wrote them.
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    if (it->first > point.index) break;
    const sv::Snapshot<Dim> s =
        it->first == point.index ? point.snapshot : sv::read_snapshot<Dim>(it->second);
    point.series.push_back({it->second.filename().string(), s.particles.size(), s.metadata.time});
  }
  return point;
}

template sv::AttributeGroup run_record_group<1>(const RunRecord<1>&);
template sv::AttributeGroup run_record_group<2>(const RunRecord<2>&);
template sv::AttributeGroup run_record_group<3>(const RunRecord<3>&);
template RestartPoint<1> find_restart_point<1>(const std::filesystem::path&, const std::string&,
                                               int);
template RestartPoint<2> find_restart_point<2>(const std::filesystem::path&, const std::string&,
                                               int);
template RestartPoint<3> find_restart_point<3>(const std::filesystem::path&, const std::string&,
                                               int);

}  // namespace shockbench::verification
