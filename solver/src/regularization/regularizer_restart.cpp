#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/regularization/regularizer_restart.hpp>

namespace shockbench::solver {
namespace {

double number(const AttributeGroup& g, const std::string& key) {
  for (const auto& [k, v] : g.attributes) {
    if (k != key) continue;
    if (const double* d = std::get_if<double>(&v)) return *d;
    if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return double(*i);
    break;
  }
  throw std::runtime_error("restart: /" + g.name + " " + key + " is missing or not a number");
}

std::int64_t count(const AttributeGroup& g, const std::string& key) {
  const double v = number(g, key);
  if (!(v >= 0) || v != std::floor(v) || v > 9.0e15)
    throw std::runtime_error("restart: /" + g.name + " " + key + " is not a count");
  return std::int64_t(v);
}

const std::vector<double>& array(const AttributeGroup& g, const std::string& key) {
  for (const auto& [k, v] : g.arrays) {
    if (k == key) return v;
  }
  throw std::runtime_error("restart: /" + g.name + " has no array " + key);
}

}  // namespace

template <int Dim>
AttributeGroup regularizer_group(const Regularizer<Dim>& regularizer) {
  const RegularizerState<Dim> s = regularizer.state();
  const RegularizationSummary<Dim>& m = regularizer.summary();
  AttributeGroup g;
  g.name = regularizer_group_name;
  AttributeList& a = g.attributes;
  a.emplace_back("StepsSince", std::int64_t(s.steps_since));
  a.emplace_back("NextId", s.next_id);
  a.emplace_back("HaveRecord", std::int64_t(s.have_record));
  a.emplace_back("FirstId", s.record.first_id);
  a.emplace_back("Count", std::int64_t(m.count));
  a.emplace_back("ByInterval", std::int64_t(m.by_interval));
  a.emplace_back("ByDisplacement", std::int64_t(m.by_displacement));
  a.emplace_back("ByUnityError", std::int64_t(m.by_unity_error));
  add_error_attributes<Dim>(a, "WorstDrift", m.worst_drift);
  a.emplace_back("LastParticles", std::int64_t(m.last_particles));
  a.emplace_back("NearestNodeFallbacks", std::int64_t(m.nearest_node_fallbacks));
  a.emplace_back("EmptyNodes", std::int64_t(m.empty_nodes));
  a.emplace_back("PositiveKernelFallbacks", std::int64_t(m.positive_kernel_fallbacks));
  a.emplace_back("LastDisplacement", m.last_displacement);
  a.emplace_back("LastUnityError", m.last_unity_error);
  g.arrays.emplace_back("Levels", std::vector<double>(s.grid.level.begin(), s.grid.level.end()));
  std::vector<double> x;
  x.reserve(s.record.x.size() * Dim);
  for (const auto& p : s.record.x)
    for (int k = 0; k < Dim; ++k) x.push_back(p[k]);
  g.arrays.emplace_back("LatticePositions", std::move(x));
  g.arrays.emplace_back("LatticeSpacings", s.record.spacing);
  return g;
}

template <int Dim>
void restore_regularizer(Regularizer<Dim>& regularizer, const AttributeGroup& g) {
  RegularizerState<Dim> s = regularizer.state();  // the plan's grid shape, then the saved state
  const std::vector<double>& levels = array(g, "Levels");
  if (levels.size() != s.grid.level.size())
    throw std::runtime_error("restart: /" + g.name + " Levels has " + std::to_string(levels.size())
                             + " cells, this run's level grid "
                             + std::to_string(s.grid.level.size()) + " (another box or hierarchy)");
  for (std::size_t c = 0; c < levels.size(); ++c) {
    if (!(levels[c] >= 0 && levels[c] <= 255 && levels[c] == std::floor(levels[c])))
      throw std::runtime_error("restart: /" + g.name + " Levels holds a value that is no level");
    s.grid.level[c] = std::uint8_t(levels[c]);
  }
  const std::vector<double>& x = array(g, "LatticePositions");
  const std::vector<double>& spacing = array(g, "LatticeSpacings");
  if (x.size() != spacing.size() * Dim)
    throw std::runtime_error("restart: /" + g.name
                             + " LatticePositions and LatticeSpacings differ in length");
  s.record.x.assign(spacing.size(), Vec<Dim>::Zero());
  for (std::size_t i = 0; i < spacing.size(); ++i)
    for (int k = 0; k < Dim; ++k) s.record.x[i][k] = x[i * Dim + k];
  s.record.spacing = spacing;
  s.record.first_id = count(g, "FirstId");
  s.have_record = count(g, "HaveRecord") != 0;
  s.steps_since = long(count(g, "StepsSince"));
  s.next_id = count(g, "NextId");
  RegularizationSummary<Dim> m;
  m.count = std::size_t(count(g, "Count"));
  m.by_interval = std::size_t(count(g, "ByInterval"));
  m.by_displacement = std::size_t(count(g, "ByDisplacement"));
  m.by_unity_error = std::size_t(count(g, "ByUnityError"));
  m.worst_drift = error_attributes<Dim>(g.attributes, "WorstDrift", std::nullopt, "/" + g.name);
  m.last_particles = std::size_t(count(g, "LastParticles"));
  m.nearest_node_fallbacks = std::size_t(count(g, "NearestNodeFallbacks"));
  m.empty_nodes = std::size_t(count(g, "EmptyNodes"));
  m.positive_kernel_fallbacks = std::size_t(count(g, "PositiveKernelFallbacks"));
  m.last_displacement = number(g, "LastDisplacement");
  m.last_unity_error = number(g, "LastUnityError");
  try {
    regularizer.restore(std::move(s));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("restart: /") + g.name + ": " + e.what());
  }
  regularizer.restore_summary(m);
}

template AttributeGroup regularizer_group<1>(const Regularizer<1>&);
template AttributeGroup regularizer_group<2>(const Regularizer<2>&);
template AttributeGroup regularizer_group<3>(const Regularizer<3>&);
template void restore_regularizer<1>(Regularizer<1>&, const AttributeGroup&);
template void restore_regularizer<2>(Regularizer<2>&, const AttributeGroup&);
template void restore_regularizer<3>(Regularizer<3>&, const AttributeGroup&);

}  // namespace shockbench::solver
