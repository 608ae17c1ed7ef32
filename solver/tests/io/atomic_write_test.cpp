#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <shockbench/verification/run/atomic_file.hpp>

namespace shockbench::verification {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, ReplacesContentsAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "shockbench_atomic_test";
  std::filesystem::remove_all(dir);
  const auto target = dir / "nested" / "results.json";
  write_file_atomically(target, "first");
  write_file_atomically(target, "second");
  EXPECT_EQ(slurp(target), "second");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(target.parent_path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, UnwritableTargetThrowsAndNamesTheFile) {
  try {
    write_file_atomically("/proc/shockbench/not-here.json", "x");
    FAIL() << "expected an exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("not-here.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shockbench::verification
