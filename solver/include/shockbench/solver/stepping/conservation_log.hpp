#pragma once
// Per-step conservation log, CSV.
//
// The file is created (truncated) with its header row when the log is constructed, and one row
// is appended and flushed per record(), so a run that crashes or is killed still leaves every
// step it completed on disk (the point, when hunting a blow-up); after close() or destruction the
// file is complete. Columns (momentum components as many as dimensions):
//   step, time, dt, mass, momentum_x[, momentum_y[, momentum_z]], kinetic_energy,
//   thermal_energy, total_energy, mass_error, momentum_x_error[, ...], energy_error
// with the errors of conservation_errors() (diagnostics.hpp) against the totals given at
// construction. Numbers are written with 17 significant digits (round-trip exact).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <shockbench/solver/core/diagnostics.hpp>

namespace shockbench::solver {

template <int Dim>
class ConservationLog {
 public:
  // Throws std::runtime_error naming the path if it cannot be opened. A restart passes the rows
  // the interrupted run logged up to its restart point (complete lines, without the header),
  // which follow the header verbatim.
  ConservationLog(const std::filesystem::path& path, const ConservedTotals<Dim>& initial,
                  std::string_view kept_rows = {});

  // The rows of a log file for steps <= last_step, as kept_rows wants them; a missing file, a
  // header of another dimension or a row that is not a number throws std::runtime_error naming
  // the file. A torn last line (a killed run) is dropped.
  static std::string rows_through(const std::filesystem::path& path, std::int64_t last_step);

  // Appends one row and flushes. Throws std::runtime_error if the write fails.
  void record(std::int64_t step, double time, double dt, const ConservedTotals<Dim>& now);

  // Flushes and closes; throws std::runtime_error if the file is not complete. Idempotent.
  void close();

  const ConservedTotals<Dim>& initial() const { return initial_; }
  static std::string header();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  ConservedTotals<Dim> initial_;
};

}  // namespace shockbench::solver
