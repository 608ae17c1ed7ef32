// The worked example of a problem added from outside the library (uniform_flow.hpp, docs/
// extending.md): registered at run time, prepared from its own case file, run and judged like
// any case, and its case file's keys validated like any other.

#include "problems/uniform_flow.hpp"

#include <string>

#include <gtest/gtest.h>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/testing/files.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/run/case_run.hpp>

namespace shockbench::verification {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(SHOCKBENCH_SOURCE_DIR) / "verification/tests/problems/cases";

TEST(UniformFlow, IsInTheTableOnceRegistered) {
  example::register_uniform_flow();
  const auto names = problem_names();
  EXPECT_EQ(names.back(), "uniform_flow");
  EXPECT_EQ(find_problem("uniform_flow")->name(), "uniform_flow");
  EXPECT_THROW(register_problem(std::make_shared<example::UniformFlow>()), std::invalid_argument);
}

TEST(UniformFlow, PreparesTheLatticeItsCaseFileDescribes) {
  example::register_uniform_flow();
  const CaseLibrary library = CaseLibrary::from_directory(kCases);
  const PreparedCase<1> c = prepare_case<1>(library, {"uniform-flow", 1, 0.0, "standard", {}});
  EXPECT_EQ(c.settings.problem, "uniform_flow");
  ASSERT_EQ(c.initial.particles.size(), 32u);  // length 1 at resolution 32
  EXPECT_EQ(c.initial.particles.v[7][0], 0.5);
  EXPECT_TRUE(c.boundary.box_faces.box.periodic[0]);
  EXPECT_FALSE(c.boundary.open());
}

// The exact solution is the initial state, so a run that moves it fails.
TEST(UniformFlow, RunStaysOnItsExactSolution) {
  example::register_uniform_flow();
  const CaseLibrary library = CaseLibrary::from_directory(kCases);
  const testing::TemporaryFolder out("shockbench_uniform_flow");
  RunOptions options;
  options.out_root = out.path;
  options.quiet = true;
  options.snapshots = false;
  const RunOutcome o = run_case(library, {"uniform-flow", 1, 0.0, "standard", {}}, options);
  ASSERT_TRUE(o.ok) << o.error;
  EXPECT_EQ(o.run["problem"], "uniform_flow");
  EXPECT_GT(o.run["steps"].get<long long>(), 10);
  ASSERT_EQ(o.errors.size(), 8u);  // rho, u, p, e; particle and volume weighting; 1D: no bins
  // No force acts on a uniform state, so velocity and energy keep it to round-off; the summation
  // density is the state's to the smoothing-length solve's tolerance (Scheme::h_tolerance), far
  // inside the S - 1 of a lattice whose masses were not calibrated (lattice_density.hpp).
  for (const ErrorRow& r : o.errors) {
    EXPECT_EQ(r.n, 32u) << r.field;
    const bool from_density = r.field == "rho" || r.field == "p";
    EXPECT_LT(r.Linf, from_density ? 1e-6 : 1e-12) << r.field << " " << r.weighting;
  }
  EXPECT_LT(o.metrics["density_spread"].get<double>(), 1e-6);
  EXPECT_TRUE(fs::exists(o.folder / "exact.csv"));
}

TEST(UniformFlow, ItsCaseFileIsValidatedLikeAnyOther) {
  example::register_uniform_flow();
  const testing::TemporaryFolder dir("shockbench_uniform_flow_cases");
  const std::string text = testing::read_whole_file(kCases / "uniform-flow.yaml");
  auto prepare = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    testing::write_text(dir.path / "uniform-flow.yaml", changed);
    const CaseLibrary library = CaseLibrary::from_directory(dir.path);
    try {
      prepare_case<1>(library, {"uniform-flow", 1, 0.0, "standard", {}});
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(prepare("  length: 1.0\n", "  length: 1.0\n  lenght: 2.0\n")
                .find("uniform-flow.yaml: unknown key InitialConditions:lenght (allowed in "
                      "InitialConditions: gamma, length, p, rho, speed)"),
            std::string::npos);
  EXPECT_NE(prepare("  rho: 1.0\n", "  rho: -1.0\n")
                .find("InitialConditions:rho = -1.0 is out of range (allowed: > 0)"),
            std::string::npos);
  EXPECT_NE(prepare("problem: uniform_flow", "problem: uniform")
                .find("Case:problem = 'uniform' is not allowed (allowed: sod, sedov, noh, wedge, "
                      "windtunnel_step, uniform_flow)"),
            std::string::npos);
}

}  // namespace
}  // namespace shockbench::verification
