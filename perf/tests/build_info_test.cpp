// The commit compiled into the program is read at build time (cmake/BuildCommit.cmake), so it is
// the checkout's HEAD when the tests run after the build. It was read when CMake configured, and
// every commit built without configuring again recorded the one before.

#include <string>

#include <gtest/gtest.h>

#include <shockbench/perf/machine_context.hpp>
#include <shockbench/verification/config/build_info.hpp>

namespace shockbench::perf {
namespace {

TEST(BuildInfo, CompiledCommitIsTheCheckoutsHead) {
  const GitState head = read_git_state(SHOCKBENCH_SOURCE_DIR);
  if (head.commit == "unknown") GTEST_SKIP() << "the sources are not a git checkout";
  std::string compiled = verification::git_commit();
  const std::string dirty = "-dirty";
  if (compiled.size() > dirty.size()
      && compiled.compare(compiled.size() - dirty.size(), dirty.size(), dirty) == 0) {
    compiled.resize(compiled.size() - dirty.size());
  }
  EXPECT_EQ(compiled, head.commit) << "git_commit() is " << verification::git_commit();
}

}  // namespace
}  // namespace shockbench::perf
