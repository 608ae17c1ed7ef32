// The `shockbench` program: one executable, one subcommand per job (see README).
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "commands.hpp"
#include <CLI/CLI.hpp>

#include <shockbench/solver/parallel/communicator.hpp>

int main(int argc, char** argv) {
  // Under mpirun every rank runs this program; without a launcher it is one rank, no MPI.
  const shockbench::solver::MpiSession mpi(argc, argv);
  const bool speaks = shockbench::solver::Communicator::world().root();
  CLI::App app{
      "ShockBench: verification and benchmarking of SPH on shock waves.\n"
      "Runs benchmark cases against exact solutions, gates accuracy and tracks performance."};
  app.set_version_flag("--version", std::string(shockbench::app::version()));
  app.require_subcommand(1);
  shockbench::app::add_all_commands(app);
  // `run` is decomposed over the ranks and `verify` and `compare` share their runs out among
  // them; the other commands would each repeat the whole job on every rank.
  if (shockbench::solver::Communicator::world().parallel() && argc > 1) {
    const std::string command = argv[1];
    bool golden = false;
    for (int k = 2; k < argc; ++k) golden = golden || std::string(argv[k]) == "--update-golden";
    if ((command != "run" && command != "verify" && command != "compare") || golden) {
      if (speaks)
        std::cerr << "shockbench " << command << (golden ? " --update-golden" : "")
                  << ": only run, verify and compare are spread over MPI ranks; run this "
                     "command without mpirun\n";
      return 2;
    }
  }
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
    if (speaks) std::cerr << "shockbench: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // No exception reaches the runtime: a failure while running is one line and status 1.
    if (speaks)
      std::cerr << "shockbench: out of memory (a smaller --resolution, or fewer --jobs, needs "
                   "less)\n";
    return 1;
  } catch (const std::exception& e) {
    if (speaks) std::cerr << "shockbench: " << e.what() << "\n";
    return 1;
  }
  return shockbench::app::exit_status();
}
