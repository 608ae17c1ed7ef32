// Running child processes (process.hpp): status, captured output, environment, arguments passed
// as they are, and the order of the parent's buffered output and the child's.

#include <cstdio>
#include <iostream>
#include <string>

#include <fcntl.h>
#include <gtest/gtest.h>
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

}  // namespace
}  // namespace shockbench::verification
