#pragma once
// The uninterrupted half of a restart test: run to t1, write a snapshot with the run's state at
// that synchronisation point, and go on to t2. The test then restarts a second run from the
// snapshot and compares the two at t2.

#include <filesystem>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::solver {

template <int Dim>
void run_past_a_restart_point(Simulation<Dim>& sim, const Box<Dim>& box,
                              const std::filesystem::path& path, double t1, double t2) {
  sim.run_until(t1);
  SnapshotMetadata<Dim> meta;
  meta.box = box;
  record_run_state(sim, meta);
  write_snapshot<Dim>(path, sim.particles(), sim.n_real(), meta);
  sim.sync_point();
  sim.run_until(t2);
}

}  // namespace shockbench::solver
