// What prepare_case makes of the run options a case or an override sets.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::verification {
namespace {

// Outflow removals wait for a rebuild by default; a run that regularizes removes at once
// (simulation.hpp), and so does any run with Run:defer_removals=false: the wedge's case file says
// so, since waiting particles at its subsonic top exit moved the shock.
TEST(CaseSetup, OutflowRemovalsWaitUnlessTheRunRegularizesOrTheKeySaysNo) {
  const CaseLibrary library = CaseLibrary::embedded();
  const auto defers = [&](const std::string& name, const std::string& variant,
                          std::vector<std::string> overrides) {
    const CaseRequest request{name, 2, 20.0, variant, std::move(overrides)};
    return prepare_case<2>(library, request).settings.options.defer_removals;
  };
  EXPECT_TRUE(defers("windtunnel-step", "standard", {}));
  EXPECT_FALSE(defers("windtunnel-step", "standard", {"Run:defer_removals=false"}));
  EXPECT_FALSE(defers("windtunnel-step", "rsph", {}));
  EXPECT_FALSE(defers("wedge", "standard", {}));
  EXPECT_TRUE(defers("wedge", "standard", {"Run:defer_removals=true"}));
  EXPECT_FALSE(defers("wedge", "rsph", {"Run:defer_removals=true"}));
}

}  // namespace
}  // namespace shockbench::verification
