#include <ctime>
#include <fstream>
#include <sstream>

#include <shockbench/perf/machine_context.hpp>
#include <shockbench/verification/suite/process.hpp>

namespace shockbench::perf {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::string read_text(const char* path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string cpu_model_from_cpuinfo(std::string_view cpuinfo) {
  for (const char* key : {"model name", "Hardware", "Processor", "cpu model"}) {
    std::size_t start = 0;
    while (start < cpuinfo.size()) {
      std::size_t end = cpuinfo.find('\n', start);
      if (end == std::string_view::npos) end = cpuinfo.size();
      const std::string_view line = cpuinfo.substr(start, end - start);
      const auto colon = line.find(':');
      if (colon != std::string_view::npos && trim(line.substr(0, colon)) == key) {
        const std::string value = trim(line.substr(colon + 1));
        if (!value.empty()) return value;
      }
      start = end + 1;
    }
  }
  return "unknown";
}

std::optional<std::array<double, 3>> load_average_from_text(std::string_view loadavg) {
  std::istringstream in{std::string(loadavg)};
  std::array<double, 3> load{};
  if (!(in >> load[0] >> load[1] >> load[2])) return std::nullopt;
  return load;
}

std::string read_cpu_model() {
  return cpu_model_from_cpuinfo(read_text("/proc/cpuinfo"));
}

std::optional<std::array<double, 3>> read_load_average() {
  return load_average_from_text(read_text("/proc/loadavg"));
}

GitState read_git_state(const std::filesystem::path& source_dir) {
  GitState g;
  verification::ProcessOptions quiet;
  quiet.capture_stdout = true;
  quiet.quiet_stderr = true;
  const std::string dir = source_dir.string();
  const auto head = verification::run_process({"git", "-C", dir, "rev-parse", "HEAD"}, quiet);
  if (head.status != 0 || trim(head.out).empty()) return g;
  g.commit = trim(head.out);
  const auto show = verification::run_process(
      {"git", "-C", dir, "show", "-s", "--format=%cI%n%ct", "HEAD"}, quiet);
  if (show.status == 0) {
    std::istringstream lines(show.out);
    std::string date, seconds;
    std::getline(lines, date);
    std::getline(lines, seconds);
    g.commit_date = trim(date);
    try {
      g.commit_time = std::stod(seconds);
    } catch (const std::exception&) {
      g.commit_time = 0.0;
    }
  }
  const auto status = verification::run_process(
      {"git", "-C", dir, "status", "--porcelain", "--untracked-files=no"}, quiet);
  g.dirty = status.status == 0 && !trim(status.out).empty();
  return g;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

}  // namespace shockbench::perf
