#include <cmath>

#include <unistd.h>

#include <shockbench/verification/run/progress.hpp>

namespace shockbench::verification {

ProgressLine::ProgressLine(std::string label, double t_end, bool quiet, std::FILE* stream)
    : label_(std::move(label)),
      t_end_(t_end),
      enabled_(!quiet && ::isatty(::fileno(stream)) != 0),
      stream_(stream),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressLine::~ProgressLine() {
  finish();
}

double ProgressLine::eta_seconds(double elapsed, double t_start, double t, double t_end) {
  const double done = t - t_start;
  if (!(done > 0) || !(t_end > t)) return 0.0;
  return elapsed * (t_end - t) / done;
}

std::string ProgressLine::format(const std::string& label, std::size_t step, double t, double dt,
                                 std::size_t particles, double eta) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s  step %zu  t %.5g  dt %.3e  N %zu  ETA %.0f s",
                label.c_str(), step, t, dt, particles, std::ceil(eta));
  return buffer;
}

void ProgressLine::update(std::size_t step, double t, double dt, std::size_t particles) {
  if (!enabled_) return;
  if (t_start_ < 0) t_start_ = t;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string line =
      format(label_, step, t, dt, particles, eta_seconds(elapsed, t_start_, t, t_end_));
  std::fprintf(stream_, "\r\033[2K%s", line.c_str());
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && drawn_) {
    std::fprintf(stream_, "\r\033[2K");
    std::fflush(stream_);
  }
  drawn_ = false;
}

}  // namespace shockbench::verification
