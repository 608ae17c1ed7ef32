// A metric never reads outside what it measures: a case whose metrics window cannot contain the
// features its metrics read at the end time (the shock of Sedov and Noh; Sod's rarefaction tail,
// contact and shock) is refused before the run, naming the window's key.

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::verification {
namespace {

MetricsSpec window(ProfileCoordinate profile, double lo, double hi) {
  MetricsSpec spec;
  spec.profile = profile;
  spec.window_lo = lo;
  spec.window_hi = hi;
  return spec;
}

const MetricWindowContext kContext{"Metrics:r_window", "sedov.yaml", "Case:end_time", 0.1,
                                   5.0 / 3.0};

// The message of check_metric_window for one feature, or "" if it passes.
std::string refusal(double position, const MetricsSpec& spec,
                    const MetricWindowContext& context = kContext) {
  try {
    check_metric_window({{"the shock", position}}, spec, context);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// r_window [0, 0.45]: the margin is 2% of 0.45, so the shock may lie out to r = 0.441.
TEST(MetricWindow, AFeatureJustInsideTheMarginPassesAndJustOutsideIsRefused) {
  const MetricsSpec spec = window(ProfileCoordinate::r, 0.0, 0.45);
  EXPECT_EQ(refusal(0.441 - 1e-9, spec), "");
  EXPECT_EQ(refusal(0.441 + 1e-9, spec),
            "sedov.yaml: Metrics:r_window [0, 0.45] does not contain the shock at r = 0.441 at "
            "t = 0.1 (gamma 1.66667) with a margin of 2% of its width (0.009): widen the window "
            "or shorten Case:end_time");
  // A radial window from r = 0 has no lower edge to keep clear of.
  EXPECT_EQ(refusal(1e-6, spec), "");
}

// x_window [-0.4, 0.4]: the margin is 2% of 0.8, on the lower edge as on the upper.
TEST(MetricWindow, AnXWindowHasTwoEdges) {
  const MetricsSpec spec = window(ProfileCoordinate::x, -0.4, 0.4);
  const MetricWindowContext context{"Metrics:x_window", "sod.yaml", "Case:end_time", 0.2, 1.4};
  EXPECT_EQ(refusal(-0.384 + 1e-9, spec, context), "");
  EXPECT_EQ(refusal(0.384 - 1e-9, spec, context), "");
  EXPECT_EQ(refusal(-0.384 - 1e-9, spec, context),
            "sod.yaml: Metrics:x_window [-0.4, 0.4] does not contain the shock at x = -0.384 at "
            "t = 0.2 (gamma 1.4) with a margin of 2% of its width (0.016): widen the window or "
            "change Case:end_time");
  EXPECT_NE(refusal(0.384 + 1e-9, spec, context).find("shorten Case:end_time"), std::string::npos);
  // A radial window that starts past the origin has a lower edge too.
  EXPECT_NE(refusal(0.1005, window(ProfileCoordinate::r, 0.1, 0.45)), "");
  EXPECT_EQ(refusal(0.1075, window(ProfileCoordinate::r, 0.1, 0.45)), "");
}

template <int Dim>
std::string prepare_refusal(const std::string& name, double resolution,
                            std::vector<std::string> overrides) {
  const CaseRequest request{name, Dim, resolution, "standard", std::move(overrides)};
  try {
    (void)prepare_case<Dim>(CaseLibrary::embedded(), request);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// The case: gamma = 5/3 to t = 0.1 in 3D puts the shock at r = 0.4585, past sedov.yaml's
// r_window [0, 0.45]; in 2D it is at r = 0.3649, inside.
TEST(MetricWindow, SedovsShockPastItsWindowIsRefusedAtSetUp) {
  const std::vector<std::string> overrides = {"InitialConditions:gamma=1.6666666666666667",
                                              "Case:end_time=0.1"};
  EXPECT_EQ(prepare_refusal<3>("sedov", 8, overrides),
            "cases/sedov.yaml: Metrics:r_window [0, 0.45] does not contain the shock at r = "
            "0.4585 at t = 0.1 (gamma 1.66667) with a margin of 2% of its width (0.009): widen "
            "the window or shorten Case:end_time");
  EXPECT_EQ(prepare_refusal<2>("sedov", 8, overrides), "");
  // The case's own end time for 3D is end_time_3d, and the message names that key.
  EXPECT_NE(prepare_refusal<3>("sedov", 8, {"Case:end_time_3d=0.1", overrides[0]})
                .find("shorten Case:end_time_3d"),
            std::string::npos);
}

// Sod's shock moves at 1.75216: it reaches x = 0.384, the window's 0.4 less the margin, at
// t = 0.21916.
TEST(MetricWindow, SodsShockAtTheEdgeOfItsWindow) {
  EXPECT_EQ(prepare_refusal<1>("sod", 50, {"Case:end_time=0.2191"}), "");
  EXPECT_EQ(prepare_refusal<1>("sod", 50, {"Case:end_time=0.2192"}),
            "cases/sod.yaml: Metrics:x_window [-0.4, 0.4] does not contain the shock at x = "
            "0.3841 at t = 0.2192 (gamma 1.4) with a margin of 2% of its width (0.016): widen "
            "the window or shorten Case:end_time");
  // Noh's shock moves out at 1/3: past r_window's 0.3 less 0.006 after t = 0.882.
  EXPECT_EQ(prepare_refusal<2>("noh", 10, {"Case:end_time=0.88"}), "");
  EXPECT_NE(prepare_refusal<2>("noh", 10, {"Case:end_time=0.885"}), "");
}

// The star state reaches to the rarefaction's tail (x = -0.07027 t, -0.01405 at t = 0.2), so the
// tail is a feature; its head (x = -0.2366) is read by no metric.
TEST(MetricWindow, SodsRarefactionTailIsAFeatureAndItsHeadIsNot) {
  EXPECT_EQ(prepare_refusal<1>("sod", 50, {"Metrics:x_window=[-0.01, 0.4]"}),
            "--set: Metrics:x_window [-0.01, 0.4] does not contain the rarefaction tail at x = "
            "-0.01405 at t = 0.2 (gamma 1.4) with a margin of 2% of its width (0.0082): widen the "
            "window or change Case:end_time");
  EXPECT_EQ(prepare_refusal<1>("sod", 50, {"Metrics:x_window=[-0.2, 0.4]"}), "");
}

// The built-in cases, at their own end times, contain their features in every dimension they
// run in: the suites (quick, full, the gates) start.
TEST(MetricWindow, EveryBuiltInCaseWithAnExactSolutionStarts) {
  const CaseLibrary library = CaseLibrary::embedded();
  for (const std::string name : {"sod", "sedov", "noh"}) {
    ParameterSet p = library.case_parameters(name);
    for (const double dim : p.numbers("Case", "dims", Range::closed(1, 3))) {
      const std::string refused = dim == 1   ? prepare_refusal<1>(name, 16, {})
                                  : dim == 2 ? prepare_refusal<2>(name, 16, {})
                                             : prepare_refusal<3>(name, 8, {});
      EXPECT_EQ(refused, "") << name << " in " << dim << "D";
    }
  }
}

}  // namespace
}  // namespace shockbench::verification
