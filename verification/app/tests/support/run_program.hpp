#pragma once
// Runs the built `shockbench` program (path from the build, SHOCKBENCH_EXE) with arguments, as a
// user would from a shell, and captures its standard output, standard error and exit status.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace shockbench::testing {

struct ProgramResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read_whole(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `arguments` is pasted into a shell command line after the program path; `input` (if not empty)
// is fed to standard input. With `timeout_seconds`, a program still running then is killed (status
// 124), so an input that was meant to be refused but starts real work cannot stall the tests.
inline ProgramResult run_shockbench(const std::string& arguments, const std::string& input = {},
                                    int timeout_seconds = 0) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("shockbench_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path in = dir / "stdin", out = dir / "stdout", err = dir / "stderr";
  {
    std::ofstream f(in, std::ios::binary);
    f << input;
  }
  const std::string limit =
      timeout_seconds > 0 ? "timeout -k 5 " + std::to_string(timeout_seconds) + " " : "";
  const std::string command = limit + std::string(SHOCKBENCH_EXE) + " " + arguments + " <"
                              + in.string() + " >" + out.string() + " 2>" + err.string();
  const int raw = std::system(command.c_str());
  ProgramResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_whole(out);
  r.err = read_whole(err);
  fs::remove_all(dir);
  return r;
}

}  // namespace shockbench::testing
