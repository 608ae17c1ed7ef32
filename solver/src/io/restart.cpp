#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/io/restart.hpp>

namespace shockbench::solver {
namespace {

double attribute(const AttributeList& list, const std::string& key) {
  for (const auto& [k, v] : list) {
    if (k != key) continue;
    if (const double* d = std::get_if<double>(&v)) return *d;
    if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return double(*i);
    throw std::runtime_error("restart: /RunState " + key + " is not a number");
  }
  throw std::runtime_error("restart: /RunState " + key + " is missing (not a ShockBench restart "
                           "file, or written by an older version)");
}

// An attribute that only runs with open boundaries write: 0 if absent.
double optional_attribute(const AttributeList& list, const std::string& key) {
  for (const auto& [k, v] : list) {
    if (k == key) return attribute(list, key);
  }
  return 0.0;
}

// A count stored as int64; a negative or fractional one is a corrupt file.
std::size_t optional_count(const AttributeList& a, const std::string& key) {
  const double v = optional_attribute(a, key);
  if (!(v >= 0) || v != std::floor(v) || v > 9.0e15)
    throw std::runtime_error("restart: /RunState " + key + " is not a count");
  return std::size_t(v);
}

}  // namespace

template <int Dim>
void add_error_attributes(AttributeList& list, const std::string& prefix,
                          const ConservationErrors<Dim>& e) {
  list.emplace_back(prefix + "Mass", e.mass);
  for (int k = 0; k < Dim; ++k)
    list.emplace_back(prefix + "Momentum" + std::to_string(k), e.momentum[k]);
  list.emplace_back(prefix + "Energy", e.energy);
}

template <int Dim>
ConservationErrors<Dim> error_attributes(const AttributeList& list, const std::string& prefix,
                                         std::optional<double> fallback, const std::string& where) {
  auto read = [&](const std::string& key) {
    for (const auto& [k, v] : list) {
      if (k != key) continue;
      if (const double* d = std::get_if<double>(&v)) return *d;
      break;
    }
    if (fallback) return *fallback;
    throw std::runtime_error("restart: " + where + " " + key + " is missing or not a number");
  };
  ConservationErrors<Dim> e;
  e.mass = read(prefix + "Mass");
  for (int k = 0; k < Dim; ++k) e.momentum[k] = read(prefix + "Momentum" + std::to_string(k));
  e.energy = read(prefix + "Energy");
  return e;
}

template <int Dim>
void record_run_state(const Simulation<Dim>& simulation, SnapshotMetadata<Dim>& metadata) {
  const RunState& s = simulation.state();
  metadata.time = s.time;
  metadata.step = s.step;
  metadata.dt = s.dt_next;
  const ConservedTotals<Dim>& initial = simulation.initial_totals();
  AttributeList& a = metadata.run_state;
  a.emplace_back("DtLast", s.dt_last);
  for (int k = 0; k < Dim; ++k) {
    a.emplace_back("BoundaryImpulse" + std::to_string(k), s.boundary_impulse[k]);
  }
  a.emplace_back("InitialMass", initial.mass);
  for (int k = 0; k < Dim; ++k) {
    a.emplace_back("InitialMomentum" + std::to_string(k), initial.momentum[k]);
  }
  a.emplace_back("InitialKinetic", initial.kinetic);
  a.emplace_back("InitialThermal", initial.thermal);
  if (simulation.boundary_spec().open() || simulation.boundary_spec().corner_fix.options.enabled) {
    a.emplace_back("InflowRowsJoined", s.inflow_rows_joined);
    a.emplace_back("InflowRowsMade", s.inflow_rows_made);
    a.emplace_back("NetMass", s.net_mass);
    for (int k = 0; k < Dim; ++k) {
      a.emplace_back("NetMomentum" + std::to_string(k), s.net_momentum[k]);
    }
    a.emplace_back("NetKinetic", s.net_kinetic);
    a.emplace_back("NetThermal", s.net_thermal);
    a.emplace_back("BoundaryWork", s.boundary_work);
  }
  const RunTallies<Dim> t = simulation.tallies();
  add_error_attributes<Dim>(a, "Worst", t.worst);
  add_error_attributes<Dim>(a, "RemapDrift", t.remap_drift);
  a.emplace_back("Remaps", std::int64_t(t.remaps));
  a.emplace_back("NeighbourRebuilds", std::int64_t(t.neighbour_rebuilds));
  a.emplace_back("ParticlesJoined", std::int64_t(t.particles_joined));
  a.emplace_back("ParticlesRemoved", std::int64_t(t.particles_removed));
  a.emplace_back("CornerFixEnergy", t.corner_fix_energy);
  // Individual time steps: the first bins after the restart read the last evaluation's signal
  // velocities, which no particle field holds.
  if (simulation.options().individual_steps) {
    const auto v_sig = simulation.signal_velocities();
    metadata.extra_groups.push_back(
        {std::string(time_steps_group), {}, {{"SignalVelocities", {v_sig.begin(), v_sig.end()}}}});
  }
}

template <int Dim>
RestartState<Dim> restart_state(const SnapshotMetadata<Dim>& metadata) {
  RestartState<Dim> r;
  r.state.time = metadata.time;
  r.state.step = metadata.step;
  r.state.dt_next = metadata.dt;
  const AttributeList& a = metadata.run_state;
  r.state.dt_last = attribute(a, "DtLast");
  for (int k = 0; k < Dim; ++k) {
    r.state.boundary_impulse[k] = attribute(a, "BoundaryImpulse" + std::to_string(k));
    r.initial.momentum[k] = attribute(a, "InitialMomentum" + std::to_string(k));
  }
  r.initial.mass = attribute(a, "InitialMass");
  r.initial.kinetic = attribute(a, "InitialKinetic");
  r.initial.thermal = attribute(a, "InitialThermal");
  r.state.inflow_rows_joined = std::int64_t(optional_count(a, "InflowRowsJoined"));
  r.state.inflow_rows_made = std::int64_t(optional_count(a, "InflowRowsMade"));
  r.state.net_mass = optional_attribute(a, "NetMass");
  for (int k = 0; k < Dim; ++k) {
    r.state.net_momentum[k] = optional_attribute(a, "NetMomentum" + std::to_string(k));
  }
  r.state.net_kinetic = optional_attribute(a, "NetKinetic");
  r.state.net_thermal = optional_attribute(a, "NetThermal");
  r.state.boundary_work = optional_attribute(a, "BoundaryWork");
  r.tallies.worst = error_attributes<Dim>(a, "Worst", 0.0, "/RunState");
  r.tallies.remap_drift = error_attributes<Dim>(a, "RemapDrift", 0.0, "/RunState");
  r.tallies.remaps = optional_count(a, "Remaps");
  r.tallies.neighbour_rebuilds = optional_count(a, "NeighbourRebuilds");
  r.tallies.particles_joined = optional_count(a, "ParticlesJoined");
  r.tallies.particles_removed = optional_count(a, "ParticlesRemoved");
  r.tallies.corner_fix_energy = optional_attribute(a, "CornerFixEnergy");
  for (const auto& g : metadata.extra_groups)
    if (g.name == time_steps_group)
      for (const auto& [name, values] : g.arrays)
        if (name == "SignalVelocities") r.signal_velocities = values;
  return r;
}

#define SHOCKBENCH_ERROR_ATTRIBUTES(D)                                                         \
  template void add_error_attributes<D>(AttributeList&, const std::string&,                    \
                                        const ConservationErrors<D>&);                         \
  template ConservationErrors<D> error_attributes<D>(const AttributeList&, const std::string&, \
                                                     std::optional<double>, const std::string&);
SHOCKBENCH_ERROR_ATTRIBUTES(1)
SHOCKBENCH_ERROR_ATTRIBUTES(2)
SHOCKBENCH_ERROR_ATTRIBUTES(3)
#undef SHOCKBENCH_ERROR_ATTRIBUTES
template void record_run_state<1>(const Simulation<1>&, SnapshotMetadata<1>&);
template void record_run_state<2>(const Simulation<2>&, SnapshotMetadata<2>&);
template void record_run_state<3>(const Simulation<3>&, SnapshotMetadata<3>&);
template RestartState<1> restart_state<1>(const SnapshotMetadata<1>&);
template RestartState<2> restart_state<2>(const SnapshotMetadata<2>&);
template RestartState<3> restart_state<3>(const SnapshotMetadata<3>&);

}  // namespace shockbench::solver
