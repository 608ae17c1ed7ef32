#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "core/enum_names.hpp"

#include <shockbench/solver/core/scheme.hpp>

namespace shockbench::solver {
namespace {

constexpr EnumNames<SmoothingMode, 3> smoothing_names{{
    {SmoothingMode::fixed, "fixed"},
    {SmoothingMode::adaptive, "adaptive"},
    {SmoothingMode::stepwise, "stepwise"},
}};
constexpr EnumNames<PairKernel, 3> pair_kernel_names{{
    {PairKernel::own, "own"},
    {PairKernel::mean_h, "mean_h"},
    {PairKernel::kernel_average, "kernel_average"},
}};
constexpr EnumNames<MomentumForm, 2> momentum_names{{
    {MomentumForm::grad_h, "grad_h"},
    {MomentumForm::monaghan92, "monaghan92"},
}};
constexpr EnumNames<ViscosityForm, 2> viscosity_names{{
    {ViscosityForm::alpha_beta, "alpha_beta"},
    {ViscosityForm::signal_velocity, "signal_velocity"},
}};
constexpr EnumNames<ViscositySwitch, 4> switch_names{{
    {ViscositySwitch::none, "none"},
    {ViscositySwitch::balsara, "balsara"},
    {ViscositySwitch::morris_monaghan, "morris_monaghan"},
    {ViscositySwitch::cullen_dehnen, "cullen_dehnen"},
}};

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

// One row of the field table: the key, the allowed range or choices (as the messages state
// them), a description, and how the field is written as text, read from text and checked.
struct Field {
  std::string key;
  std::string allowed;
  std::string description;
  std::function<std::string(const Scheme&)> text;
  std::function<void(Scheme&, std::string_view key, std::string_view text)> read;
  // Throws std::invalid_argument naming the key and the allowed range; empty: any value.
  std::function<void(const Scheme&, const Field&)> check;
};

using Range = bool (*)(double value, const Scheme& s);

// A real number; validate() requires it finite and in_range.
Field number_field(std::string key, double Scheme::*member, std::string allowed, Range in_range,
                   std::string description) {
  return {std::move(key),
          std::move(allowed),
          std::move(description),
          [member](const Scheme& s) { return number(s.*member); },
          [member](Scheme& s, std::string_view key, std::string_view text) {
            s.*member = parse_number(key, text);
          },
          [member, in_range](const Scheme& s, const Field& f) {
            const double v = s.*member;
            require(std::isfinite(v) && in_range(v, s), f.key, v, f.allowed);
          }};
}

// An integer; text that is not a whole number (or beyond 1e9) is rejected.
Field integer_field(std::string key, int Scheme::*member, std::string allowed, Range in_range,
                    std::string description) {
  return {std::move(key),
          std::move(allowed),
          std::move(description),
          [member](const Scheme& s) { return std::to_string(s.*member); },
          [member](Scheme& s, std::string_view key, std::string_view text) {
            const double n = parse_number(key, text);
            if (n != std::floor(n) || std::abs(n) > 1e9) {
              throw std::invalid_argument("scheme parameter " + std::string(key) + ": '"
                                          + std::string(text) + "' is not an integer");
            }
            s.*member = static_cast<int>(n);
          },
          [member, in_range](const Scheme& s, const Field& f) {
            const double v = s.*member;
            require(in_range(v, s), f.key, v, f.allowed);
          }};
}

// One of an enum's names; parse throws listing them.
template <typename Enum>
Field choice_field(std::string key, Enum Scheme::*member, std::string allowed,
                   Enum (*parse)(std::string_view), std::string description) {
  return {std::move(key),
          std::move(allowed),
          std::move(description),
          [member](const Scheme& s) { return std::string(to_string(s.*member)); },
          [member, parse](Scheme& s, std::string_view, std::string_view text) {
            s.*member = parse(text);
          },
          {}};
}

std::string kernel_names() {
  std::string allowed;
  for (const KernelType type : all_kernel_types) {
    allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(type));
  }
  return allowed;
}

bool positive(double v, const Scheme&) {
  return v > 0.0;
}
bool non_negative(double v, const Scheme&) {
  return v >= 0.0;
}

// The one list of the Scheme's fields, in the order of parameters() (validate() checks them in
// this order too).
const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> t;
    t.push_back(
        {"name",
         "any text",
         "a label for this variant in reports",
         [](const Scheme& s) { return s.name; },
         [](Scheme& s, std::string_view, std::string_view text) { s.name = std::string(text); },
         {}});
    t.push_back(choice_field("kernel", &Scheme::kernel, kernel_names(), parse_kernel,
                             "the smoothing kernel"));
    // Past 4 every particle would see thousands of neighbours in 3D (and the set-up's lattice
    // sums a lattice that wide): no variant is meant that way, so it is a mistake.
    t.push_back(number_field(
        "eta", &Scheme::eta, "in (0, 4]",
        [](double v, const Scheme&) { return v > 0.0 && v <= 4.0; },
        "h over the mean particle spacing, h = eta (m/rho)^(1/d)"));
    t.push_back(choice_field("smoothing", &Scheme::smoothing, allowed_names(smoothing_names),
                             parse_smoothing_mode, "how h is found"));
    t.push_back(number_field(
        "h_tolerance", &Scheme::h_tolerance, "in (0, 0.01]",
        [](double v, const Scheme&) { return v > 0.0 && v <= 1e-2; },
        "relative error of h (rho/m)^(1/d) against eta in the h solve"));
    t.push_back(integer_field(
        "h_max_iterations", &Scheme::h_max_iterations, "in [1, 1000]",
        [](double v, const Scheme&) { return v >= 1 && v <= 1000; },
        "iterations of the h solve (Newton-Raphson with bisection fallback)"));
    Field pair = choice_field("pair_kernel", &Scheme::pair_kernel, allowed_names(pair_kernel_names),
                              parse_pair_kernel,
                              "the kernel of a pair in density and force (non-own: stepwise h)");
    pair.check = [](const Scheme& s, const Field&) {
      if (s.pair_kernel != PairKernel::own && s.smoothing != SmoothingMode::stepwise) {
        throw std::invalid_argument("scheme parameter pair_kernel = "
                                    + std::string(to_string(s.pair_kernel))
                                    + " needs smoothing = stepwise (allowed otherwise: own)");
      }
    };
    t.push_back(std::move(pair));
    t.push_back(choice_field("momentum", &Scheme::momentum, allowed_names(momentum_names),
                             parse_momentum_form, "the momentum equation"));
    t.push_back(number_field(
        "gamma", &Scheme::gamma, "> 1", [](double v, const Scheme&) { return v > 1.0; },
        "ideal-gas adiabatic index, P = (gamma - 1) rho u"));
    t.push_back(choice_field("viscosity", &Scheme::viscosity, allowed_names(viscosity_names),
                             parse_viscosity_form, "the artificial viscosity"));
    Field alpha = number_field("alpha", &Scheme::alpha, ">= 0", non_negative,
                               "viscosity strength (the reference alpha with a switch)");
    alpha.check = [plain = alpha.check](const Scheme& s, const Field& f) {
      plain(s, f);
      if (s.viscosity_switch == ViscositySwitch::morris_monaghan
          || s.viscosity_switch == ViscositySwitch::cullen_dehnen) {
        // alpha is the reference strength the per-particle alpha_i is measured against.
        require(s.alpha > 0.0, "alpha", s.alpha, "> 0 with a time-dependent viscosity switch");
      }
    };
    t.push_back(std::move(alpha));
    t.push_back(number_field("beta", &Scheme::beta, ">= 0", non_negative,
                             "quadratic viscosity coefficient"));
    t.push_back(number_field("epsilon", &Scheme::epsilon, "> 0", positive,
                             "mu's regulariser: r^2 + epsilon h^2"));
    t.push_back(choice_field("viscosity_switch", &Scheme::viscosity_switch,
                             allowed_names(switch_names), parse_viscosity_switch,
                             "how alpha varies (none: constant)"));
    t.push_back(number_field("alpha_min", &Scheme::alpha_min, ">= 0", non_negative,
                             "floor of a time-dependent alpha_i"));
    t.push_back(number_field(
        "alpha_max", &Scheme::alpha_max, ">= alpha_min",
        [](double v, const Scheme& s) { return v >= s.alpha_min; },
        "ceiling of a time-dependent alpha_i"));
    t.push_back(number_field("switch_decay", &Scheme::switch_decay, "> 0", positive,
                             "sigma in the decay time tau = h/(sigma c)"));
    t.push_back(number_field("balsara_epsilon", &Scheme::balsara_epsilon, "> 0", positive,
                             "eps' in Balsara's factor (guards against div = curl = 0)"));
    t.push_back({"conductivity",
                 "true, false",
                 "artificial thermal conductivity (Price 2008)",
                 [](const Scheme& s) { return std::string(s.conductivity ? "true" : "false"); },
                 [](Scheme& s, std::string_view key, std::string_view text) {
                   s.conductivity = parse_bool(key, text);
                 },
                 {}});
    t.push_back(
        number_field("alpha_u", &Scheme::alpha_u, ">= 0", non_negative, "conductivity strength"));
    t.push_back(number_field(
        "cfl", &Scheme::cfl, "in (0, 1)",
        [](double v, const Scheme&) { return v > 0.0 && v < 1.0; }, "C in dt = C h/v_sig"));
    t.push_back(number_field(
        "force_factor", &Scheme::force_factor, "in (0, 1]",
        [](double v, const Scheme&) { return v > 0.0 && v <= 1.0; },
        "dt <= force_factor sqrt(h/|a|)"));
    return t;
  }();
  return table;
}

}  // namespace

std::string_view to_string(SmoothingMode mode) {
  return enum_name(mode, smoothing_names);
}
std::string_view to_string(MomentumForm form) {
  return enum_name(form, momentum_names);
}
std::string_view to_string(ViscosityForm form) {
  return enum_name(form, viscosity_names);
}
std::string_view to_string(ViscositySwitch type) {
  return enum_name(type, switch_names);
}
std::string_view to_string(PairKernel kernel) {
  return enum_name(kernel, pair_kernel_names);
}

SmoothingMode parse_smoothing_mode(std::string_view name) {
  return parse_enum("smoothing mode", name, smoothing_names);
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
  for (const Field& f : fields()) {
    if (f.check) f.check(*this, f);
  }
}

std::vector<SchemeFieldInfo> scheme_fields() {
  std::vector<SchemeFieldInfo> out;
  for (const Field& f : fields()) out.push_back({f.key, f.allowed, f.description});
  return out;
}

std::vector<std::pair<std::string, std::string>> parameters(const Scheme& s) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Field& f : fields()) {
    out.emplace_back(f.key, f.text(s));
    if (f.key == "name") out.emplace_back("reference", describe(s));
  }
  return out;
}

void set_parameter(Scheme& s, std::string_view key, std::string_view value) {
  for (const Field& f : fields()) {
    if (f.key == key) {
      f.read(s, key, value);
      return;
    }
  }
  std::string allowed;
  for (const Field& f : fields()) allowed += (allowed.empty() ? "" : ", ") + f.key;
  throw std::invalid_argument("scheme parameter '" + std::string(key)
                              + "' is unknown (allowed: " + allowed + ")");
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
