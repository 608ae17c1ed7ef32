#pragma once
// What a Simulation carries between steps beside the particles (what a restart needs), and what
// one step reports.

#include <array>
#include <cstddef>
#include <cstdint>

#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/solver/hydro/time_step.hpp>

namespace shockbench::solver {

// The state of the integrator between steps, beside the particles: what a restart needs.
struct RunState {
  std::int64_t step = 0;
  double time = 0.0;
  double dt_next = 0.0;                      // the step the last evaluation allows
  double dt_last = 0.0;                      // the previous step (d(div v)/dt uses it)
  std::array<double, 3> boundary_impulse{};  // I of the momentum balance (first Dim entries)
  // Open boundaries (zero without): inflow rows joined, and the net flux F_in - F_out.
  std::int64_t inflow_rows_joined = 0;
  std::int64_t inflow_rows_made = 0;  // the buffer's upstream end (inflow.hpp, rows_made)
  double net_mass = 0.0, net_kinetic = 0.0, net_thermal = 0.0;
  std::array<double, 3> net_momentum{};
  double boundary_work = 0.0;  // W of the energy balance (see simulation.hpp)
};

// Counts and extremes over a run so far: nothing a step reads, but what the run reports at its
// end, so a restart carries them to report what the uninterrupted run would.
template <int Dim>
struct RunTallies {
  ConservationErrors<Dim> worst;        // Simulation::worst_errors()
  ConservationErrors<Dim> remap_drift;  // Simulation::remap_drift()
  std::size_t remaps = 0, neighbour_rebuilds = 0;
  std::size_t particles_joined = 0, particles_removed = 0;
  double corner_fix_energy = 0.0;
};

struct StepReport {
  std::int64_t step = 0;
  double time = 0.0;
  double dt = 0.0;
  TimeStepCriterion limiter = TimeStepCriterion::courant;
  bool rebuilt = false;
  std::size_t ghosts = 0;
  std::size_t reflections = 0;
  std::size_t density_retries = 0;  // rebuilds because h outgrew the lists
  std::size_t joined = 0;           // particles that joined from the inflow buffer
  std::size_t removed = 0;          // particles removed at the outflows
  std::size_t corner_resets = 0;    // particles the corner fix reset
  std::size_t active = 0;           // particles this step updated (all of them: global steps)
  std::size_t woken = 0;            // individual steps: particles woken in mid-step
};

}  // namespace shockbench::solver
