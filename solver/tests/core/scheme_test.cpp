#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using shockbench::testing::close_rel;

// The message must name the parameter and state the allowed range.
void expect_rejected(const std::function<void(Scheme&)>& change, const std::string& key,
                     const std::string& range) {
  Scheme s;
  change(s);
  try {
    s.validate();
    ADD_FAILURE() << key << ": accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_NE(what.find(range), std::string::npos) << what;
  }
}

TEST(Scheme, DefaultsAreValid) {
  EXPECT_NO_THROW(Scheme{}.validate());
}

TEST(Scheme, ValidateNamesTheParameterAndItsRange) {
  expect_rejected([](Scheme& s) { s.cfl = 0.0; }, "cfl", "in (0, 1)");
  expect_rejected([](Scheme& s) { s.cfl = 1.0; }, "cfl", "in (0, 1)");
  expect_rejected([](Scheme& s) { s.eta = 0.0; }, "eta", "in (0, 4]");
  expect_rejected([](Scheme& s) { s.eta = -1.0; }, "eta", "in (0, 4]");
  expect_rejected([](Scheme& s) { s.eta = 3.1e9; }, "eta", "in (0, 4]");
  expect_rejected([](Scheme& s) { s.alpha = -0.1; }, "alpha", ">= 0");
  expect_rejected([](Scheme& s) { s.beta = -1.0; }, "beta", ">= 0");
  expect_rejected([](Scheme& s) { s.gamma = 1.0; }, "gamma", "> 1");
  expect_rejected([](Scheme& s) { s.epsilon = 0.0; }, "epsilon", "> 0");
  expect_rejected([](Scheme& s) { s.h_tolerance = 0.0; }, "h_tolerance", "in (0, 0.01]");
  expect_rejected([](Scheme& s) { s.h_max_iterations = 0; }, "h_max_iterations", "[1, 1000]");
  expect_rejected([](Scheme& s) { s.alpha_max = 0.05; }, "alpha_max", ">= alpha_min");
  expect_rejected([](Scheme& s) { s.switch_decay = 0.0; }, "switch_decay", "> 0");
  expect_rejected([](Scheme& s) { s.balsara_epsilon = 0.0; }, "balsara_epsilon", "> 0");
  expect_rejected([](Scheme& s) { s.alpha_u = -1.0; }, "alpha_u", ">= 0");
  expect_rejected([](Scheme& s) { s.force_factor = 0.0; }, "force_factor", "in (0, 1]");
  expect_rejected(
      [](Scheme& s) {
        s.viscosity_switch = ViscositySwitch::morris_monaghan;
        s.alpha = 0.0;
      },
      "alpha", "> 0 with a time-dependent viscosity switch");
  Scheme only_beta;
  only_beta.alpha = 0.0;  // pure beta viscosity is fine without a switch
  EXPECT_NO_THROW(only_beta.validate());
}

TEST(Scheme, EnumNamesRoundTripAndUnknownNamesListTheAllowedOnes) {
  for (auto m : {SmoothingMode::fixed, SmoothingMode::adaptive, SmoothingMode::stepwise}) {
    EXPECT_EQ(parse_smoothing_mode(to_string(m)), m);
  }
  for (auto k : {PairKernel::own, PairKernel::mean_h, PairKernel::kernel_average}) {
    EXPECT_EQ(parse_pair_kernel(to_string(k)), k);
  }
  for (auto m : {MomentumForm::grad_h, MomentumForm::monaghan92}) {
    EXPECT_EQ(parse_momentum_form(to_string(m)), m);
  }
  for (auto v : {ViscosityForm::alpha_beta, ViscosityForm::signal_velocity}) {
    EXPECT_EQ(parse_viscosity_form(to_string(v)), v);
  }
  for (auto w : {ViscositySwitch::none, ViscositySwitch::balsara, ViscositySwitch::morris_monaghan,
                 ViscositySwitch::cullen_dehnen}) {
    EXPECT_EQ(parse_viscosity_switch(to_string(w)), w);
  }
  try {
    parse_viscosity_switch("cd");
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("morris_monaghan"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_momentum_form("gradh"), std::invalid_argument);
  EXPECT_THROW(parse_smoothing_mode("levels"), std::invalid_argument);
  EXPECT_THROW(parse_pair_kernel("mean"), std::invalid_argument);
  EXPECT_THROW(parse_viscosity_form(""), std::invalid_argument);
}

TEST(Scheme, EveryParameterIsListedAndReadsBack) {
  Scheme s;
  s.name = "variant b";
  s.eta = 1.5;
  s.smoothing = SmoothingMode::stepwise;
  s.pair_kernel = PairKernel::mean_h;
  s.h_tolerance = 1e-8;
  s.h_max_iterations = 30;
  s.momentum = MomentumForm::monaghan92;
  s.gamma = 5.0 / 3.0;
  s.viscosity = ViscosityForm::signal_velocity;
  s.alpha = 0.8;
  s.beta = 3.0;
  s.epsilon = 0.02;
  s.viscosity_switch = ViscositySwitch::cullen_dehnen;
  s.alpha_min = 0.0;
  s.alpha_max = 1.5;
  s.switch_decay = 0.2;
  s.balsara_epsilon = 2e-4;
  s.conductivity = true;
  s.alpha_u = 0.5;
  s.cfl = 0.2;
  s.force_factor = 0.3;
  const auto listed = parameters(s);
  EXPECT_EQ(listed.size(), 23u);  // 22 fields + "reference"
  Scheme back;
  for (const auto& [key, value] : listed) {
    if (key != "reference") set_parameter(back, key, value);
  }
  EXPECT_EQ(parameters(back), listed);
  EXPECT_NE(describe(s).find("Price 2008"), std::string::npos);
  EXPECT_NE(describe(s).find("Cullen & Dehnen 2010"), std::string::npos);
  EXPECT_NE(describe(Scheme{}).find("Price 2012 eqs. (43)-(45)"), std::string::npos);
}

TEST(Scheme, TheFieldTableListsEveryParameterWithItsRangeOrChoices) {
  std::vector<std::string> keys;
  for (const auto& f : scheme_fields()) {
    keys.push_back(f.key);
    EXPECT_FALSE(f.allowed.empty()) << f.key;
    EXPECT_FALSE(f.description.empty()) << f.key;
  }
  const std::vector<std::string> expected{
      "name",         "kernel",           "eta",          "smoothing",
      "h_tolerance",  "h_max_iterations", "pair_kernel",  "momentum",
      "gamma",        "viscosity",        "alpha",        "beta",
      "epsilon",      "viscosity_switch", "alpha_min",    "alpha_max",
      "switch_decay", "balsara_epsilon",  "conductivity", "alpha_u",
      "cfl",          "force_factor"};
  EXPECT_EQ(keys, expected);
  std::vector<std::string> listed;
  for (const auto& [key, value] : parameters(Scheme{})) {
    if (key != "reference") listed.push_back(key);
  }
  EXPECT_EQ(listed, expected);
  const auto allowed_of = [](const std::string& key) {
    for (const auto& f : scheme_fields()) {
      if (f.key == key) return f.allowed;
    }
    return std::string();
  };
  EXPECT_EQ(allowed_of("cfl"), "in (0, 1)");
  EXPECT_EQ(allowed_of("alpha_max"), ">= alpha_min");
  EXPECT_EQ(allowed_of("viscosity_switch"), "none, balsara, morris_monaghan, cullen_dehnen");
  EXPECT_EQ(allowed_of("kernel"), "cubic, quartic, quintic, wendland-c2, wendland-c4, wendland-c6");
  // The message of a bad value states the listed range (one line: key, value, range).
  Scheme s;
  s.force_factor = 2.0;
  try {
    s.validate();
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "scheme parameter force_factor = 2 is out of range: must be in (0, 1]");
  }
  try {
    set_parameter(s, "smoothing", "levels");
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "smoothing mode 'levels' is unknown (allowed: " + allowed_of("smoothing") + ")");
  }
}

TEST(Scheme, SetParameterRejectsUnknownKeysAndBadValues) {
  Scheme s;
  EXPECT_THROW(set_parameter(s, "cfl_number", "0.3"), std::invalid_argument);
  EXPECT_THROW(set_parameter(s, "cfl", "0.3x"), std::invalid_argument);
  EXPECT_THROW(set_parameter(s, "conductivity", "yes"), std::invalid_argument);
  EXPECT_THROW(set_parameter(s, "h_max_iterations", "2.5"), std::invalid_argument);
  EXPECT_THROW(set_parameter(s, "kernel", "gaussian"), std::invalid_argument);
  EXPECT_THROW(set_parameter(s, "reference", "x"), std::invalid_argument);
  set_parameter(s, "cfl", "0.25");
  EXPECT_EQ(s.cfl, 0.25);
  Scheme pair;  // a symmetric pair kernel needs the stepwise mode (h not solved with rho)
  pair.pair_kernel = PairKernel::kernel_average;
  EXPECT_THROW(pair.validate(), std::invalid_argument);
  pair.smoothing = SmoothingMode::stepwise;
  EXPECT_NO_THROW(pair.validate());
}

TEST(EquationOfState, IdealGasPressureAndSoundSpeed) {
  // P = (gamma - 1) rho u; c = sqrt(gamma P / rho): rho = 1, u = 2.5, gamma = 1.4 gives P = 1,
  // c = sqrt(1.4) (the Sod left state).
  const IdealGas gas{1.4};
  EXPECT_TRUE(close_rel(gas.pressure(1.0, 2.5), 1.0, 1e-15, "P"));
  EXPECT_TRUE(close_rel(gas.sound_speed(1.0, 1.0), std::sqrt(1.4), 1e-15, "c"));
  EXPECT_TRUE(close_rel(gas.internal_energy(0.125, 0.1), 2.0, 1e-15, "u"));
  ParticleSet<2> p;
  p.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    p.rho[i] = 1.0 + static_cast<double>(i);
    p.u[i] = 0.5;
  }
  apply_equation_of_state(p, IdealGas{5.0 / 3.0}, 1, 3);
  EXPECT_EQ(p.p[0], 0.0);  // outside [begin, end)
  EXPECT_TRUE(close_rel(p.p[2], 2.0 / 3.0 * 3.0 * 0.5, 1e-15, "P of particle 2"));
  EXPECT_TRUE(close_rel(p.cs[1], std::sqrt(5.0 / 3.0 * 2.0 / 3.0 * 0.5), 1e-15, "c of 1"));
}

}  // namespace
}  // namespace shockbench::solver
