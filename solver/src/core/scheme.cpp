#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

#include <shockbench/solver/core/scheme.hpp>

namespace shockbench::solver {
namespace {

template <typename Enum, std::size_t N>
Enum parse_enum(std::string_view what, std::string_view name,
                const std::array<std::pair<std::string_view, Enum>, N>& table) {
  std::string allowed;
  for (const auto& [text, value] : table) {
    if (text == name) return value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(text);
  }
  throw std::invalid_argument(std::string(what) + " '" + std::string(name)
                              + "' is unknown (allowed: " + allowed + ")");
}

constexpr std::array<std::pair<std::string_view, SmoothingMode>, 3> smoothing_names{{
    {"fixed", SmoothingMode::fixed},
    {"adaptive", SmoothingMode::adaptive},
    {"stepwise", SmoothingMode::stepwise},
}};
constexpr std::array<std::pair<std::string_view, PairKernel>, 3> pair_kernel_names{{
    {"own", PairKernel::own},
    {"mean_h", PairKernel::mean_h},
    {"kernel_average", PairKernel::kernel_average},
}};
constexpr std::array<std::pair<std::string_view, MomentumForm>, 2> momentum_names{{
    {"grad_h", MomentumForm::grad_h},
    {"monaghan92", MomentumForm::monaghan92},
}};
constexpr std::array<std::pair<std::string_view, ViscosityForm>, 2> viscosity_names{{
    {"alpha_beta", ViscosityForm::alpha_beta},
    {"signal_velocity", ViscosityForm::signal_velocity},
}};
constexpr std::array<std::pair<std::string_view, ViscositySwitch>, 4> switch_names{{
    {"none", ViscositySwitch::none},
    {"balsara", ViscositySwitch::balsara},
    {"morris_monaghan", ViscositySwitch::morris_monaghan},
    {"cullen_dehnen", ViscositySwitch::cullen_dehnen},
}};

template <typename Enum, std::size_t N>
std::string_view name_of(Enum value,
                         const std::array<std::pair<std::string_view, Enum>, N>& table) {
  for (const auto& [text, v] : table) {
    if (v == value) return text;
  }
  return "unknown";
}

// Shortest text that reads back to the same double.
std::string number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

double parse_number(std::string_view key, std::string_view text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw std::invalid_argument("scheme parameter " + std::string(key) + ": '" + std::string(text)
                                + "' is not a number");
  }
  return value;
}

bool parse_bool(std::string_view key, std::string_view text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  throw std::invalid_argument("scheme parameter " + std::string(key) + ": '" + std::string(text)
                              + "' is not a boolean (allowed: true, false)");
}

void require(bool ok, std::string_view key, double value, std::string_view range) {
  if (!ok) {
    throw std::invalid_argument("scheme parameter " + std::string(key) + " = " + number(value)
                                + " is out of range: must be " + std::string(range));
  }
}

}  // namespace

std::string_view to_string(SmoothingMode mode) {
  return name_of(mode, smoothing_names);
}
std::string_view to_string(MomentumForm form) {
  return name_of(form, momentum_names);
}
std::string_view to_string(ViscosityForm form) {
  return name_of(form, viscosity_names);
}
std::string_view to_string(ViscositySwitch type) {
  return name_of(type, switch_names);
}

SmoothingMode parse_smoothing_mode(std::string_view name) {
  return parse_enum("smoothing mode", name, smoothing_names);
}
std::string_view to_string(PairKernel kernel) {
  return name_of(kernel, pair_kernel_names);
}
PairKernel parse_pair_kernel(std::string_view name) {
  return parse_enum("pair kernel", name, pair_kernel_names);
}
MomentumForm parse_momentum_form(std::string_view name) {
  return parse_enum("momentum form", name, momentum_names);
}
ViscosityForm parse_viscosity_form(std::string_view name) {
  return parse_enum("viscosity form", name, viscosity_names);
}
ViscositySwitch parse_viscosity_switch(std::string_view name) {
  return parse_enum("viscosity switch", name, switch_names);
}

void Scheme::validate() const {
  const auto finite = [](double x) { return std::isfinite(x); };
  require(finite(eta) && eta > 0.0, "eta", eta, "> 0");
  require(finite(h_tolerance) && h_tolerance > 0.0 && h_tolerance <= 1e-2, "h_tolerance",
          h_tolerance, "in (0, 0.01]");
  require(h_max_iterations >= 1 && h_max_iterations <= 1000, "h_max_iterations", h_max_iterations,
          "in [1, 1000]");
  if (pair_kernel != PairKernel::own && smoothing != SmoothingMode::stepwise) {
    throw std::invalid_argument("scheme parameter pair_kernel = "
                                + std::string(to_string(pair_kernel))
                                + " needs smoothing = stepwise (allowed otherwise: own)");
  }
  require(finite(gamma) && gamma > 1.0, "gamma", gamma, "> 1");
  require(finite(alpha) && alpha >= 0.0, "alpha", alpha, ">= 0");
  require(finite(beta) && beta >= 0.0, "beta", beta, ">= 0");
  require(finite(epsilon) && epsilon > 0.0, "epsilon", epsilon, "> 0");
  require(finite(alpha_min) && alpha_min >= 0.0, "alpha_min", alpha_min, ">= 0");
  require(finite(alpha_max) && alpha_max >= alpha_min, "alpha_max", alpha_max, ">= alpha_min");
  require(finite(switch_decay) && switch_decay > 0.0, "switch_decay", switch_decay, "> 0");
  require(finite(balsara_epsilon) && balsara_epsilon > 0.0, "balsara_epsilon", balsara_epsilon,
          "> 0");
  if (viscosity_switch == ViscositySwitch::morris_monaghan
      || viscosity_switch == ViscositySwitch::cullen_dehnen) {
    // alpha is the reference strength the per-particle alpha_i is measured against.
    require(alpha > 0.0, "alpha", alpha, "> 0 with a time-dependent viscosity switch");
  }
  require(finite(alpha_u) && alpha_u >= 0.0, "alpha_u", alpha_u, ">= 0");
  require(finite(cfl) && cfl > 0.0 && cfl < 1.0, "cfl", cfl, "in (0, 1)");
  require(finite(force_factor) && force_factor > 0.0 && force_factor <= 1.0, "force_factor",
          force_factor, "in (0, 1]");
}

std::vector<std::pair<std::string, std::string>> parameters(const Scheme& s) {
  return {
      {"name", s.name},
      {"reference", describe(s)},
      {"kernel", std::string(to_string(s.kernel))},
      {"eta", number(s.eta)},
      {"smoothing", std::string(to_string(s.smoothing))},
      {"h_tolerance", number(s.h_tolerance)},
      {"h_max_iterations", std::to_string(s.h_max_iterations)},
      {"pair_kernel", std::string(to_string(s.pair_kernel))},
      {"momentum", std::string(to_string(s.momentum))},
      {"gamma", number(s.gamma)},
      {"viscosity", std::string(to_string(s.viscosity))},
      {"alpha", number(s.alpha)},
      {"beta", number(s.beta)},
      {"epsilon", number(s.epsilon)},
      {"viscosity_switch", std::string(to_string(s.viscosity_switch))},
      {"alpha_min", number(s.alpha_min)},
      {"alpha_max", number(s.alpha_max)},
      {"switch_decay", number(s.switch_decay)},
      {"balsara_epsilon", number(s.balsara_epsilon)},
      {"conductivity", s.conductivity ? "true" : "false"},
      {"alpha_u", number(s.alpha_u)},
      {"cfl", number(s.cfl)},
      {"force_factor", number(s.force_factor)},
  };
}

void set_parameter(Scheme& s, std::string_view key, std::string_view value) {
  const auto num = [&] { return parse_number(key, value); };
  if (key == "name") {
    s.name = std::string(value);
  } else if (key == "kernel") {
    s.kernel = parse_kernel(value);
  } else if (key == "eta") {
    s.eta = num();
  } else if (key == "smoothing") {
    s.smoothing = parse_smoothing_mode(value);
  } else if (key == "h_tolerance") {
    s.h_tolerance = num();
  } else if (key == "h_max_iterations") {
    const double n = num();
    if (n != std::floor(n) || std::abs(n) > 1e9) {
      throw std::invalid_argument("scheme parameter h_max_iterations: '" + std::string(value)
                                  + "' is not an integer");
    }
    s.h_max_iterations = static_cast<int>(n);
  } else if (key == "pair_kernel") {
    s.pair_kernel = parse_pair_kernel(value);
  } else if (key == "momentum") {
    s.momentum = parse_momentum_form(value);
  } else if (key == "gamma") {
    s.gamma = num();
  } else if (key == "viscosity") {
    s.viscosity = parse_viscosity_form(value);
  } else if (key == "alpha") {
    s.alpha = num();
  } else if (key == "beta") {
    s.beta = num();
  } else if (key == "epsilon") {
    s.epsilon = num();
  } else if (key == "viscosity_switch") {
    s.viscosity_switch = parse_viscosity_switch(value);
  } else if (key == "alpha_min") {
    s.alpha_min = num();
  } else if (key == "alpha_max") {
    s.alpha_max = num();
  } else if (key == "switch_decay") {
    s.switch_decay = num();
  } else if (key == "balsara_epsilon") {
    s.balsara_epsilon = num();
  } else if (key == "conductivity") {
    s.conductivity = parse_bool(key, value);
  } else if (key == "alpha_u") {
    s.alpha_u = num();
  } else if (key == "cfl") {
    s.cfl = num();
  } else if (key == "force_factor") {
    s.force_factor = num();
  } else {
    std::string allowed;
    for (const auto& [k, v] : parameters(Scheme{})) {
      if (k != "reference") allowed += (allowed.empty() ? "" : ", ") + k;
    }
    throw std::invalid_argument("scheme parameter '" + std::string(key)
                                + "' is unknown (allowed: " + allowed + ")");
  }
}

std::string describe(const Scheme& s) {
  std::string text;
  if (s.pair_kernel != PairKernel::own) {
    text += s.pair_kernel == PairKernel::mean_h
                ? "symmetric SPH with the pair kernel W((h_i + h_j)/2) in density and force"
                : "symmetric SPH with the kernel average [W(h_i) + W(h_j)]/2 in density and force "
                  "(Hernquist & Katz 1989; Monaghan 1992 form)";
  } else {
    text += s.momentum == MomentumForm::grad_h
                ? (s.smoothing == SmoothingMode::adaptive
                       ? "grad-h SPH, Price 2012 eqs. (43)-(45)"
                       : "two-term variable-h SPH with Omega = 1 (Price 2012 eqs. (43)-(45))")
                : "symmetrised SPH with kernel-averaged gradient, Monaghan 1992";
  }
  text += "; ";
  text += s.smoothing == SmoothingMode::adaptive
              ? "h = eta (m/rho)^(1/d) by Newton-Raphson/bisection (Price 2012 sec. 2.6)"
              : (s.smoothing == SmoothingMode::stepwise
                     ? "stepwise h = h_0 2^-level, changed only at regularization (Regularized "
                       "SPH, Omang, Borve & Trulsen)"
                     : "fixed h");
  text += "; viscosity ";
  text += s.viscosity == ViscosityForm::alpha_beta
              ? "alpha-beta, Monaghan 1992"
              : "signal velocity v_sig = c_i + c_j - beta w, Monaghan 1997 / Price 2012 sec. 4";
  switch (s.viscosity_switch) {
    case ViscositySwitch::none:
      break;
    case ViscositySwitch::balsara:
      text += ", Balsara 1995 switch";
      break;
    case ViscositySwitch::morris_monaghan:
      text += ", Morris & Monaghan 1997 switch (source factor of Rosswog et al. 2000)";
      break;
    case ViscositySwitch::cullen_dehnen:
      text += ", Cullen & Dehnen 2010 switch (simplified as in SWIFT SPHENIX / Phantom)";
      break;
  }
  if (s.conductivity) text += "; artificial conductivity, Price 2008";
  text += "; ideal gas; time step Monaghan 1997 signal velocity and Monaghan 1992 force criterion";
  text += "; kernel " + std::string(to_string(s.kernel));
  return text;
}

}  // namespace shockbench::solver
