#pragma once
// A progress line for long runs (step, t, dt, particles, ETA): redrawn in place on a terminal at
// most a few times a second, silent when quiet or when the stream is not a terminal, so logs
// stay clean.

#include <chrono>
#include <cstdio>
#include <string>

namespace shockbench::verification {

class ProgressLine {
 public:
  // `label` prefixes the line (e.g. "sod 1D n=400"); enabled only if !quiet and `stream` is a tty.
  ProgressLine(std::string label, double t_end, bool quiet, std::FILE* stream = stdout);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  void update(std::size_t step, double t, double dt, std::size_t particles);
  // Clears the line (the caller then prints its summary).
  void finish();

  // Estimated seconds left from elapsed wall time and simulated-time progress.
  static double eta_seconds(double elapsed, double t_start, double t, double t_end);
  static std::string format(const std::string& label, std::size_t step, double t, double dt,
                            std::size_t particles, double eta);

 private:
  std::string label_;
  double t_end_;
  bool enabled_;
  std::FILE* stream_;
  bool drawn_ = false;
  double t_start_ = -1.0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace shockbench::verification
