#include <fstream>
#include <thread>

#include "shockbench_commit.hpp"

#include <shockbench/verification/config/build_info.hpp>

namespace shockbench::verification {

std::string git_commit() {
  return SHOCKBENCH_GIT_COMMIT;
}
std::string build_flags() {
  return SHOCKBENCH_BUILD_FLAGS;
}
std::string code_version() {
  return "0.1.0";
}

std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

}  // namespace shockbench::verification
