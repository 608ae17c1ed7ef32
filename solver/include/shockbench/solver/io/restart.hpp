#pragma once
// A snapshot as a restart file: the integrator state of a Simulation goes into the snapshot's
// /RunState (beside Step, Time and TimeStep), and comes back out to build a restarted
// Simulation that repeats the uninterrupted run bit for bit (simulation.hpp explains why).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::solver {

// The snapshot group of a run on individual time steps: its array SignalVelocities.
inline constexpr std::string_view time_steps_group = "TimeSteps";

// Sets time, step, dt and run_state of `metadata` from the simulation (keys DtLast,
// BoundaryImpulse<k>, InitialMass, InitialMomentum<k>, InitialKinetic, InitialThermal; with open
// boundaries or the corner fix also InflowRowsJoined, InflowRowsMade, NetMass, NetMomentum<k>,
// NetKinetic, NetThermal, BoundaryWork, which restart_state reads as 0 when absent), and the run's
// tallies (Worst*, RemapDrift*, Remaps, NeighbourRebuilds, ParticlesJoined, ParticlesRemoved,
// CornerFixEnergy; 0 when absent, as in files of older versions).
template <int Dim>
void record_run_state(const Simulation<Dim>& simulation, SnapshotMetadata<Dim>& metadata);

// Conservation errors as the attributes <prefix>Mass, <prefix>Momentum<k>, <prefix>Energy.
template <int Dim>
void add_error_attributes(AttributeList& list, const std::string& prefix,
                          const ConservationErrors<Dim>& errors);
// Reads them back; a missing one reads as `fallback` if given, else throws std::runtime_error
// naming it (`where`: the group, for the message).
template <int Dim>
ConservationErrors<Dim> error_attributes(const AttributeList& list, const std::string& prefix,
                                         std::optional<double> fallback, const std::string& where);

template <int Dim>
struct RestartState {
  RunState state;
  ConservedTotals<Dim> initial;
  RunTallies<Dim> tallies;  // pass to Simulation::restore_tallies
  // Individual time steps: the signal velocities of the last evaluation, in the file's particle
  // order (pass to Simulation::restore_signal_velocities); empty otherwise.
  std::vector<double> signal_velocities;
};

// Reads it back; throws std::runtime_error naming the missing /RunState attribute.
template <int Dim>
RestartState<Dim> restart_state(const SnapshotMetadata<Dim>& metadata);

}  // namespace shockbench::solver
