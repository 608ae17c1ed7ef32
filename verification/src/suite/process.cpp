#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <shockbench/solver/parallel/communicator.hpp>
#include <shockbench/verification/suite/process.hpp>

extern char** environ;

namespace shockbench::verification {
namespace {

// The inherited environment with the overrides applied, as "KEY=VALUE" strings.
std::vector<std::string> child_environment(const ProcessOptions& options) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& [k, v] : options.environment) replaced = replaced || k == key;
    if (options.without_launcher_environment && solver::MpiSession::launcher_variable(key))
      continue;
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [k, v] : options.environment) env.push_back(k + "=" + v);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (auto& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  if (argv.empty()) throw std::invalid_argument("run_process: argv is empty");
  // Everything the child needs is prepared before fork: between fork and exec only
  // async-signal-safe calls are made.
  std::vector<std::string> args = argv;
  std::vector<std::string> env = child_environment(options);
  std::vector<char*> arg_pointers = pointers(args);
  std::vector<char*> env_pointers = pointers(env);
  std::string directory = options.working_directory ? options.working_directory->string() : "";

  int pipe_fds[2] = {-1, -1};
  if (options.capture_stdout && ::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("run_process: pipe: ") + std::strerror(errno));
  }
  // Closed on a successful exec; carries errno back when exec fails, so "could not start" (-1) is
  // told apart from a program that exits 127.
  int exec_fds[2] = {-1, -1};
  if (::pipe2(exec_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("run_process: pipe: ") + std::strerror(errno));
  }
  // What we wrote before the child starts must come out before what it writes: the child
  // shares our standard output and error, and exec discards its copy of our buffers, so a
  // buffered summary would come out after the child's lines. std::cout has a buffer of its own
  // only when it is not synchronized with stdio; std::cerr is unit-buffered.
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("run_process: fork: ") + std::strerror(errno));
  if (pid == 0) {
    // A child must not outlive a killed parent and go on writing into a folder that --resume is
    // cleaning and re-running (the signal comes when the forking thread ends, which waits for us).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before the line above
    if (options.capture_stdout) {
      ::dup2(pipe_fds[1], STDOUT_FILENO);
      ::close(pipe_fds[0]);
      ::close(pipe_fds[1]);
    } else if (options.stdout_to_stderr) {
      ::dup2(STDERR_FILENO, STDOUT_FILENO);
    }
    if (options.quiet_stderr) {
      const int null_fd = ::open("/dev/null", O_WRONLY);
      if (null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
    }
    if (!directory.empty() && ::chdir(directory.c_str()) != 0) {
      const int error = errno;
      [[maybe_unused]] const ssize_t w = ::write(exec_fds[1], &error, sizeof error);
      ::_exit(127);
    }
    ::close(exec_fds[0]);
    ::execvpe(arg_pointers[0], arg_pointers.data(), env_pointers.data());
    const int error = errno;
    [[maybe_unused]] const ssize_t w = ::write(exec_fds[1], &error, sizeof error);
    ::_exit(127);
  }
  ::close(exec_fds[1]);
  int exec_error = 0;
  const bool exec_failed = ::read(exec_fds[0], &exec_error, sizeof exec_error) > 0;
  ::close(exec_fds[0]);
  ProcessResult result;
  if (options.capture_stdout) {
    ::close(pipe_fds[1]);
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
      if (n > 0) {
        result.out.append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        break;
      }
    }
    ::close(pipe_fds[0]);
  }
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0) {
    if (errno != EINTR) return result;
  }
  if (exec_failed) {
    result.status = -1;
  } else if (WIFEXITED(raw)) {
    result.status = WEXITSTATUS(raw);
  } else if (WIFSIGNALED(raw)) {
    result.status = 128 + WTERMSIG(raw);
  }
  return result;
}

}  // namespace shockbench::verification
