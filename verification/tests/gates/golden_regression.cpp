// Regression gates: each golden run made again (one thread, as stored) must reproduce the values
// stored in verification/golden/ to 1e-9 relative. A failure lists every value that moved; if
// the change was meant, regenerate with `shockbench verify --update-golden` and commit the files.

#include <fstream>

#include <gtest/gtest.h>

#include <shockbench/verification/gates/golden.hpp>
#include <shockbench/verification/run/run_cache.hpp>

namespace shockbench::verification {

inline void PrintTo(const CaseRequest& r, std::ostream* os) {
  *os << run_folder_name(r.case_name, r.dim, r.variant, r.resolution);
}

namespace {

class Golden : public ::testing::TestWithParam<CaseRequest> {};

TEST_P(Golden, RepeatsItsStoredValues) {
  const CaseRequest& request = GetParam();
  const auto file = golden_file(
      std::filesystem::path(SHOCKBENCH_SOURCE_DIR) / "verification" / "golden", request);
  std::ifstream in(file);
  ASSERT_TRUE(in) << file << " is missing: run `shockbench verify --update-golden`";
  const nlohmann::json stored = nlohmann::json::parse(in);
  RunCache cache("gate-runs", CaseLibrary::embedded());
  const nlohmann::json now = golden_values(request, cache.get(request));
  const auto differences = compare_golden(stored, now);
  for (const auto& d : differences) {
    ADD_FAILURE() << file.filename().string() << ": " << d.key << " stored " << d.stored << ", now "
                  << d.now;
  }
}

std::string name_of(const ::testing::TestParamInfo<CaseRequest>& info) {
  std::string name = run_folder_name(info.param.case_name, info.param.dim, info.param.variant,
                                     info.param.resolution);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Runs, Golden, ::testing::ValuesIn(golden_requests()), name_of);

}  // namespace
}  // namespace shockbench::verification
