#include <cstdio>

#include <shockbench/verification/config/number_text.hpp>

namespace shockbench::verification {

std::string formatted(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string exact_text(double v) {
  return formatted("%.17g", v);
}

std::string short_text(double v) {
  return formatted("%g", v);
}

}  // namespace shockbench::verification
