#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_abs;
using shockbench::testing::close_rel;

// Three real particles and one ghost (index 3, which the totals must ignore).
ParticleSet<2> hand_made() {
  ParticleSet<2> p;
  p.resize(4);
  p.m = {1.0, 2.0, 3.0, 100.0};
  p.v = {Vec<2>(1, 0), Vec<2>(0, -1), Vec<2>(2, 2), Vec<2>(50, 50)};
  p.u = {1.0, 0.5, 2.0, 100.0};
  p.rho = {1.0, 1.0, 1.0, 1.0};
  p.p = {0.4, 0.2, 0.8, 40.0};
  p.cs = {1.0, 1.0, 1.0, 1.0};
  p.h = {0.1, 0.1, 0.1, 0.1};
  p.id = {40, 42, 44, -1};
  return p;
}

TEST(Diagnostics, TotalsOfAHandMadeSet) {
  const auto t = conserved_totals(hand_made(), 3);
  // By hand: M = 1 + 2 + 3; P = (1 + 0 + 6, 0 - 2 + 6); Ek = (1 + 2 + 24) / 2; Eth = 1 + 1 + 6.
  EXPECT_EQ(t.mass, 6.0);
  EXPECT_EQ(t.momentum, Vec<2>(7.0, 4.0));
  EXPECT_EQ(t.kinetic, 13.5);
  EXPECT_EQ(t.thermal, 8.0);
  EXPECT_EQ(t.total(), 21.5);
}

TEST(Diagnostics, TotalsAreCompensatedSums) {
  // 1 + 1000 * 1e-16: a naive sum stays at 1 (each 1e-16 is below half an ulp of 1).
  ParticleSet<1> p;
  p.resize(1001);
  p.m[0] = 1.0;
  for (std::size_t i = 1; i < p.size(); ++i) p.m[i] = 1e-16;
  const auto t = conserved_totals(p, p.size());
  EXPECT_TRUE(close_rel(t.mass, 1.0 + 1e-13, 1e-16, "compensated mass"));
}

TEST(Diagnostics, ConservationErrorsAreRelativeToTheInitialTotals) {
  ConservedTotals<3> a;
  a.mass = 2.0;
  a.momentum = Vec<3>(0, 0, 0);
  a.kinetic = 0.0;
  a.thermal = 4.0;  // at rest: the momentum scale is sqrt(2 M E) = 4
  ConservedTotals<3> b = a;
  b.mass = 2.0 * (1 + 1e-10);
  b.momentum = Vec<3>(0.4, -0.8, 0);
  b.kinetic = 1.0;
  b.thermal = 2.0;
  const auto e = conservation_errors(a, b);
  EXPECT_TRUE(close_rel(e.mass, 1e-10, 1e-6, "mass error"));
  EXPECT_TRUE(close_abs(e.momentum[0], 0.1, 1e-15, "momentum x error"));
  EXPECT_TRUE(close_abs(e.momentum[1], -0.2, 1e-15, "momentum y error"));
  EXPECT_TRUE(close_abs(e.energy, -0.25, 1e-15, "energy error"));
}

TEST(Diagnostics, NanCheckNamesParticleFieldValueStepAndTime) {
  auto p = hand_made();
  EXPECT_FALSE(find_invalid_particle(p, 3, 0, 0.0).has_value());
  EXPECT_NO_THROW(check_finite_and_positive(p, 3, 0, 0.0));
  p.rho[1] = std::numeric_limits<double>::quiet_NaN();
  p.u[2] = -1.0;
  try {
    check_finite_and_positive(p, 3, 120, 0.25);
    FAIL() << "expected a throw";
  } catch (const InvalidParticleError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("particle id 42"), std::string::npos) << what;
    EXPECT_NE(what.find("rho = nan"), std::string::npos) << what;
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
    EXPECT_NE(what.find("step 120"), std::string::npos) << what;
    EXPECT_NE(what.find("time 0.25"), std::string::npos) << what;
    EXPECT_EQ(e.detail().index, 1u);
    EXPECT_EQ(e.detail().field, "rho");
  }
  p.rho[1] = 1.0;
  const auto bad = find_invalid_particle(p, 3, 7, 1.5);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->id, 44);
  EXPECT_EQ(bad->field, "u");
  EXPECT_EQ(bad->value, -1.0);
  EXPECT_EQ(bad->problem, "is negative");
}

TEST(Diagnostics, NanCheckCoversVectorsAndPositivityAndIgnoresGhosts) {
  auto p = hand_made();
  p.x[3] = Vec<2>(INFINITY, 0);  // a ghost: not checked
  EXPECT_FALSE(find_invalid_particle(p, 3, 0, 0.0).has_value());
  p.v[2][1] = -INFINITY;
  auto bad = find_invalid_particle(p, 3, 0, 0.0);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->field, "v[1]");
  p.v[2][1] = 0.0;
  p.h[0] = 0.0;
  bad = find_invalid_particle(p, 3, 0, 0.0);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->id, 40);
  EXPECT_EQ(bad->field, "h");
  EXPECT_EQ(bad->problem, "is not positive");
}

// check_finite_and_positive skips the detailed search when a quick pass over every field finds
// nothing: that pass must reject every bad value the detailed search names, field by field.
TEST(Diagnostics, QuickPassRejectsEveryBadValueOfEveryField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(ParticleSet<2>&, double)>>> fields = {
      {"x[1]", [](ParticleSet<2>& p, double v) { p.x[1][1] = v; }},
      {"v[0]", [](ParticleSet<2>& p, double v) { p.v[1][0] = v; }},
      {"a[1]", [](ParticleSet<2>& p, double v) { p.a[1][1] = v; }},
      {"m", [](ParticleSet<2>& p, double v) { p.m[1] = v; }},
      {"rho", [](ParticleSet<2>& p, double v) { p.rho[1] = v; }},
      {"u", [](ParticleSet<2>& p, double v) { p.u[1] = v; }},
      {"p", [](ParticleSet<2>& p, double v) { p.p[1] = v; }},
      {"cs", [](ParticleSet<2>& p, double v) { p.cs[1] = v; }},
      {"h", [](ParticleSet<2>& p, double v) { p.h[1] = v; }},
      {"dudt", [](ParticleSet<2>& p, double v) { p.dudt[1] = v; }},
      {"omega", [](ParticleSet<2>& p, double v) { p.omega[1] = v; }},
      {"alpha", [](ParticleSet<2>& p, double v) { p.alpha[1] = v; }},
  };
  for (const auto& [name, set] : fields) {
    for (double bad : {nan, double(INFINITY), -double(INFINITY)}) {
      auto p = hand_made();
      set(p, bad);
      try {
        check_finite_and_positive(p, 3, 5, 0.5);
        ADD_FAILURE() << name << " = " << bad << " passed the check";
      } catch (const InvalidParticleError& e) {
        EXPECT_EQ(e.detail().field, name);
        EXPECT_EQ(e.detail().index, 1u);
      }
    }
  }
  // Zero or negative where the field must be positive, negative where it must be >= 0.
  for (const char* name : {"m", "rho", "h"}) {
    auto p = hand_made();
    for (const auto& [n, set] : fields) {
      if (n == name) set(p, 0.0);
    }
    EXPECT_THROW(check_finite_and_positive(p, 3, 5, 0.5), InvalidParticleError) << name;
  }
  for (const char* name : {"u", "p", "cs"}) {
    auto p = hand_made();
    for (const auto& [n, set] : fields) {
      if (n == name) set(p, -1e-300);
    }
    EXPECT_THROW(check_finite_and_positive(p, 3, 5, 0.5), InvalidParticleError) << name;
    for (const auto& [n, set] : fields) {
      if (n == name) set(p, 0.0);  // zero is allowed
    }
    EXPECT_NO_THROW(check_finite_and_positive(p, 3, 5, 0.5)) << name;
  }
}

}  // namespace
}  // namespace shockbench::solver
