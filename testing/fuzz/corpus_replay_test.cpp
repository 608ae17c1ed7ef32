// Every input of the committed corpora (testing/fuzz/corpus/<target>/: the seeds, and each input
// a fuzzer once found to crash or hang) goes through its reader again in every build, so a fixed
// finding stays fixed without a fuzzing toolchain. A crash, a sanitizer report (debug preset) or
// an exception the reader does not document fails the test.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "targets/fuzz_targets.hpp"
#include <gtest/gtest.h>

namespace shockbench::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_of(std::string_view target) {
  std::vector<fs::path> files;
  const fs::path folder = fs::path(SHOCKBENCH_FUZZ_DIR) / "corpus" / std::string(target);
  if (!fs::is_directory(folder)) return files;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class CorpusReplay : public ::testing::TestWithParam<NamedTarget> {};

TEST_P(CorpusReplay, EveryInputIsReadOrRefusedWithTheReadersOwnError) {
  const auto files = corpus_of(GetParam().name);
  // A target whose seeds went missing would pass without reading anything.
  ASSERT_GE(files.size(), 5u) << "corpus of " << GetParam().name << " has too few inputs";
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(
        GetParam().run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, CorpusReplay, ::testing::ValuesIn(all_targets()),
                         [](const ::testing::TestParamInfo<NamedTarget>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace shockbench::fuzz
