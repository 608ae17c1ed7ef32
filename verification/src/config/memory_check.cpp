#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

#include <shockbench/verification/config/memory_check.hpp>
#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

double bytes_per_particle(int dim) {
  return 512.0 * std::pow(2.0, dim - 1);
}

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024.0;
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void check_memory(double particles, int dim, double limit_bytes) {
  const double need = particles * bytes_per_particle(dim);
  if (std::isfinite(need) && need <= limit_bytes) return;
  char line[320];
  std::snprintf(line, sizeof line,
                "--resolution: %.3g particles need about %.3g GiB; %.3g GiB are available (a "
                "larger Run:memory_limit in GiB allows more)",
                particles, need / kGiB, limit_bytes / kGiB);
  throw ParameterError(line);
}

}  // namespace shockbench::verification
