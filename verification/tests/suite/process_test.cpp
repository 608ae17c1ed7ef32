// Running child processes (process.hpp): status, captured output, environment, arguments passed
// as they are, the order of the parent's buffered output and the child's, and a child's death
// with its parent.

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <shockbench/testing/files.hpp>
#include <shockbench/verification/suite/process.hpp>

namespace shockbench::verification {
namespace {

using shockbench::testing::read_whole_file;
using shockbench::testing::TemporaryFolder;

TEST(Process, StatusOutputAndEnvironment) {
  ProcessOptions o;
  o.capture_stdout = true;
  o.environment = {{"SHOCKBENCH_TEST_VALUE", "forty two"}};
  const auto r = run_process({"sh", "-c", "echo \"$SHOCKBENCH_TEST_VALUE\"; exit 3"}, o);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.out, "forty two\n");
  // Arguments are passed as they are, never re-parsed by a shell.
  const auto q = run_process({"printf", "%s|", "a b", "$HOME", "*"}, o);
  EXPECT_EQ(q.out, "a b|$HOME|*|");
  EXPECT_EQ(run_process({"/nonexistent/program"}, o).status, -1);
}

// Our standard output goes to a file for the duration (fully buffered then, as when the program's
// output is redirected); "ours" is written without a newline so that no buffering mode flushes
// it by itself.
TEST(Process, WhatWeWroteBeforeComesOutBeforeTheChildsOutput) {
  TemporaryFolder dir("process_order");
  const auto file = dir.path / "out.txt";
  std::cout.flush();
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  ASSERT_GE(saved, 0);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ::dup2(fd, STDOUT_FILENO);
  ::close(fd);
  std::cout << "ours|";
  std::printf("stdio|");
  const auto r = run_process({"sh", "-c", "echo theirs"});
  std::cout.flush();
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(read_whole_file(file), "ours|stdio|theirs\n");
}

// A child does not outlive a parent that is killed: it would go on writing where the parent's
// next run (a --resume) writes.
TEST(Process, AChildDiesWithItsKilledParent) {
  TemporaryFolder dir("process_orphan");
  const auto pid_file = dir.path / "child.pid";
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    run_process({"sh", "-c",
                 "echo $$ > " + pid_file.string() + ".tmp; mv " + pid_file.string() + ".tmp "
                     + pid_file.string() + "; exec sleep 30"});
    ::_exit(0);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!std::filesystem::exists(pid_file)
         && std::chrono::steady_clock::now() - start < std::chrono::seconds(10)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  ASSERT_TRUE(std::filesystem::exists(pid_file));
  const pid_t child = std::stoi(read_whole_file(pid_file));
  // Gone, or a zombie waiting for init to reap it: either way it runs no more.
  const auto running = [&] {
    const std::string stat = read_whole_file("/proc/" + std::to_string(child) + "/stat");
    const auto close = stat.rfind(')');
    return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
  };
  const auto killed = std::chrono::steady_clock::now();
  while (running() && std::chrono::steady_clock::now() - killed < std::chrono::seconds(5)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(running()) << "the child outlived its killed parent";
  if (running()) ::kill(child, SIGKILL);
}

}  // namespace
}  // namespace shockbench::verification
