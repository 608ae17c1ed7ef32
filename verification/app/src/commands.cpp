#include "commands.hpp"

namespace shockbench::app {
namespace {
int status = 0;
}

std::string_view version() {
  return "0.1.0";
}
void set_exit_status(int s) {
  status = s;
}
int exit_status() {
  return status;
}

void add_all_commands(CLI::App& app) {
  add_reference_command(app);
  add_verify_command(app);
  add_run_command(app);
  add_compare_command(app);
  add_judge_command(app);
  add_perf_command(app);
}

}  // namespace shockbench::app
