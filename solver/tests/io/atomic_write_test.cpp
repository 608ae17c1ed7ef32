#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include <shockbench/solver/io/atomic_write.hpp>

namespace shockbench::solver {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicWrite, ReplacesContentsAndLeavesNoTemporary) {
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

TEST(AtomicWrite, UnwritableTargetThrowsAndNamesTheFile) {
  try {
    write_file_atomically("/proc/shockbench/not-here.json", "x");
    FAIL() << "expected an exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("not-here.json"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, TheTemporaryIsASiblingNamedForThisProcess) {
  const std::filesystem::path target = "out/run.json";
  EXPECT_EQ(temporary_path(target),
            std::filesystem::path("out/run.json.tmp." + std::to_string(::getpid())));
}

TEST(AtomicWrite, AFailingWriterLeavesTheTargetAndNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "shockbench_atomic_failing_test";
  std::filesystem::remove_all(dir);
  const auto target = dir / "results.json";
  write_file_atomically(target, "kept");
  try {
    write_atomically(target, [](const std::filesystem::path& tmp) {
      std::ofstream(tmp) << "half";
      throw std::runtime_error("writer failed");
    });
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "writer failed");
  }
  EXPECT_EQ(slurp(target), "kept");
  EXPECT_FALSE(std::filesystem::exists(temporary_path(target)));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shockbench::solver
