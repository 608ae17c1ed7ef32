#pragma once
// Where `shockbench run --restart` continues an interrupted run: the last complete snapshot of
// its folder that this configuration wrote, and the run's own record in it (/RunRecord: the
// configuration hash, the particle steps so far, the reference totals of conservation.csv and
// the regularization's start change), with the conservation rows and XDMF entries up to it.
// docs/output-files.md describes the files.

#include <filesystem>
#include <string>
#include <vector>

#include <shockbench/solver/io/restart.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/solver/io/xdmf.hpp>

namespace shockbench::verification {

inline constexpr const char* run_record_group_name = "RunRecord";

// What a run loop carries from step to step beside the Simulation and the Regularizer.
template <int Dim>
struct RunRecord {
  std::string configuration_hash;
  double particle_steps = 0.0;
  solver::ConservedTotals<Dim> log_initial;              // conservation.csv's reference totals
  solver::ConservationErrors<Dim> regularization_start;  // the start transfer's change
};

template <int Dim>
solver::AttributeGroup run_record_group(const RunRecord<Dim>& record);

template <int Dim>
struct RestartPoint {
  std::filesystem::path file;  // the snapshot restarted from
  int index = 0;               // its output index (snapshot_<index>.h5)
  solver::Snapshot<Dim> snapshot;
  solver::RestartState<Dim> state;
  RunRecord<Dim> record;
  std::string log_rows;                   // conservation.csv's rows up to the snapshot's step
  std::vector<solver::XdmfEntry> series;  // snapshots 0 .. index
  const solver::AttributeGroup* regularizer = nullptr;  // in snapshot, if the run regularizes
};

// The last snapshot_<k>.h5 of `folder` (k <= last_index) that reads completely and carries
// /RunRecord; throws ParameterError (one line, naming the folder or file) if there is none, if it
// was written by another configuration (hash differs) or if conservation.csv is missing.
// Snapshots that do not read (a kill during a write leaves only a temporary file, but a file
// damaged otherwise) are passed over, with one line on stderr each.
template <int Dim>
RestartPoint<Dim> find_restart_point(const std::filesystem::path& folder,
                                     const std::string& configuration_hash, int last_index);

}  // namespace shockbench::verification
