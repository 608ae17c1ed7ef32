// The `shockbench` program: one executable, one subcommand per job (see README).
#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{
      "ShockBench: verification and benchmarking of SPH on shock waves.\n"
      "Runs benchmark cases against exact solutions, gates accuracy and tracks performance."};
  app.set_version_flag("--version", std::string(shockbench::app::version()));
  app.require_subcommand(1);
  shockbench::app::add_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line naming the option and what is allowed; exit status 2 for every bad input.
    std::cerr << "shockbench: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // No exception reaches the runtime: a failure while running is one line and status 1.
    std::cerr << "shockbench: out of memory (a smaller --resolution, or fewer --jobs, needs "
                 "less)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "shockbench: " << e.what() << "\n";
    return 1;
  }
  return shockbench::app::exit_status();
}
