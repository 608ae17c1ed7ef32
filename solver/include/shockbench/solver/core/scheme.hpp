#pragma once
// The SPH method variant as plain data, chosen at run time. The hot loops are instantiated per
// kernel, dimension and formulation (see hydro_pair.hpp), so these choices cost nothing inside
// them. Every field is recorded in output files through parameters(); every field can be set
// from text through set_parameter() (case files, --set key=value). Both, and validate(), read
// one table of the fields (scheme.cpp; listed by scheme_fields()): a new field is added there.
//
// Equations and the papers they come from:
//   momentum grad_h     Price 2012 (JCP 231:759) eqs. (43)-(45) (the numbering SWIFT's "Minimal"
//                       scheme cites): P_i/(Omega_i rho_i^2) grad W(h_i) + P_j/(Omega_j rho_j^2)
//                       grad W(h_j); with SmoothingMode::fixed, Omega = 1 and this is the two-term
//                       variable-h form of Spheral's Oslo hydro.
//   momentum monaghan92 Monaghan 1992 (ARA&A 30:543): (P_i/rho_i^2 + P_j/rho_j^2) grad W_bar_ij,
//                       W_bar the kernel average (Hernquist & Katz 1989).
//   viscosity alpha_beta       Monaghan 1992: Pi = (-alpha c_bar mu + beta mu^2)/rho_bar,
//                              mu = h_bar v_ij.x_ij/(r^2 + epsilon h_bar^2), approaching pairs
//                              only.
//   viscosity signal_velocity  Monaghan 1997 (JCP 136:298) as written in Price 2012 sec. 4:
//                              Pi = -1/2 alpha v_sig w/rho_bar, v_sig = c_i + c_j - beta w,
//                              w = v_ij.x_hat_ij < 0. Chosen: the c_i + c_j form with the shared
//                              beta (default 2). SWIFT's Minimal scheme uses this form with beta
//                              = 3.
//   switch balsara        Balsara 1995 (JCP 121:357): f = |div v|/(|div v| + |curl v| + eps' c/h).
//   switch morris_monaghan Morris & Monaghan 1997 (JCP 136:41) with the (alpha_max - alpha) source
//                          factor of Rosswog et al. 2000: dalpha/dt = -(alpha - alpha_min)/tau
//                          + max(-div v, 0)(alpha_max - alpha), tau = h/(sigma c).
//   switch cullen_dehnen  Cullen & Dehnen 2010 (MNRAS 408:669), simplified as in SWIFT's SPHENIX
//                         and Phantom (Price et al. 2018): d(div v)/dt by backward difference,
//                         limiter xi = max(-div v,0)^2/(max(-div v,0)^2 + |curl v|^2).
//   conductivity          Price 2008 (JCP 227:10040): du_i += sum m_j alpha_u v_sig^u (u_i - u_j)
//                         /rho_bar grad W_bar, v_sig^u = sqrt(|P_i - P_j|/rho_bar).
//   time step             C h_i/v_sig,i (Monaghan 1997; Price 2012 sec. 4) and
//                         force_factor sqrt(h_i/|a_i|) (Monaghan 1992).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <shockbench/solver/core/kernel_type.hpp>

namespace shockbench::solver {

// How h is found.
enum class SmoothingMode {
  fixed,     // h is left unchanged by the density pass; Omega = 1
  adaptive,  // grad-h: h = eta (m/rho)^(1/d) solved with rho (Price 2012 sec. 2.6)
  stepwise,  // Regularized SPH levels (docs/method.md sec. 2): h = h_0 2^-level, set by the
             // regularization (regularize.hpp) and left unchanged by the density pass; Omega = 1
};

// The kernel a pair (i, j) uses in the density sum and the pressure force (docs/method.md sec. 2
// item 3, level_pair.hpp). `own`: each side its own h, as the momentum form says (gather density
// rho_i = sum m_j W(h_i)); the others need SmoothingMode::stepwise and make density and force
// symmetric in i, j: rho_i = sum m_j W_ij, dv_i/dt = -sum m_j (P_i/rho_i^2 + P_j/rho_j^2
// + Pi_ij) grad W_ij (the monaghan92 form; grad_h coincides with it when Omega = 1 and both sides
// share one kernel) with
//   mean_h          W_ij = W(h_ij), h_ij = (h_i + h_j)/2
//   kernel_average  W_ij = [W(h_i) + W(h_j)]/2 (Hernquist & Katz 1989).
enum class PairKernel { own, mean_h, kernel_average };

enum class MomentumForm {
  grad_h,      // Price 2012 eqs. (43)-(45), with Omega_i, Omega_j
  monaghan92,  // Monaghan 1992 symmetrised form with the kernel-averaged gradient
};

enum class ViscosityForm {
  alpha_beta,       // Monaghan 1992
  signal_velocity,  // Monaghan 1997 / Price 2012
};

enum class ViscositySwitch {
  none,             // alpha constant
  balsara,          // Balsara 1995 shear limiter on a constant alpha
  morris_monaghan,  // Morris & Monaghan 1997 time-dependent alpha_i
  cullen_dehnen,    // Cullen & Dehnen 2010 (simplified, see above)
};

struct Scheme {
  std::string name = "sph";  // a label for this variant in reports

  // Kernel and smoothing length. h = eta (m/rho)^(1/d); eta is h over the mean particle spacing.
  KernelType kernel = KernelType::cubic;
  double eta = 1.2;  // CubicSpline::default_eta (Price 2012 sec. 2.6); set it with the kernel
  SmoothingMode smoothing = SmoothingMode::adaptive;
  double h_tolerance = 1e-6;  // relative error of h (rho/m)^(1/d) against eta in the h solve
  int h_max_iterations = 64;  // Newton-Raphson with bisection fallback

  PairKernel pair_kernel = PairKernel::own;  // non-own needs smoothing = stepwise

  MomentumForm momentum = MomentumForm::grad_h;
  double gamma = 1.4;  // ideal-gas adiabatic index, P = (gamma - 1) rho u

  // Artificial viscosity. With a time-dependent switch, alpha is the reference strength and the
  // initial alpha_i; the pair term is scaled by the mean of alpha_i/alpha (so beta scales with
  // alpha_i, as beta = 2 alpha in Morris & Monaghan 1997).
  ViscosityForm viscosity = ViscosityForm::alpha_beta;
  double alpha = 1.0;
  double beta = 2.0;
  double epsilon = 0.01;  // mu's regulariser: r^2 + epsilon h^2 (Monaghan 1992)
  ViscositySwitch viscosity_switch = ViscositySwitch::none;
  double alpha_min = 0.1;         // Morris & Monaghan 1997 (alpha* = 0.1); CD2010 intends 0
  double alpha_max = 2.0;         // Price 2004 value as used by SWIFT (Rosswog et al. 2000 use 1.5)
  double switch_decay = 0.1;      // sigma in tau = h/(sigma c) (MM97, ~0.1-0.2); CD2010's l
  double balsara_epsilon = 1e-4;  // eps' in Balsara's f (guards against div = curl = 0)

  // Artificial thermal conductivity (Price 2008).
  bool conductivity = false;
  double alpha_u = 1.0;

  // Time step.
  double cfl = 0.3;            // C in dt = C h/v_sig
  double force_factor = 0.25;  // dt <= force_factor sqrt(h/|a|)

  // Throws std::invalid_argument naming the first bad parameter and its allowed range.
  void validate() const;
};

// One row of the field table: the key, the allowed range or choices (as validate() and
// set_parameter() state them in their messages) and a one-line description.
struct SchemeFieldInfo {
  std::string key;
  std::string allowed;
  std::string description;
};
// Every field, in the order of parameters().
std::vector<SchemeFieldInfo> scheme_fields();

// Every parameter as (key, value) text, in a fixed order, for output files; includes "reference"
// (the papers and equations of the chosen variant, see describe()).
std::vector<std::pair<std::string, std::string>> parameters(const Scheme& scheme);

// Sets one parameter from text (the keys of parameters(), except "reference"). Throws
// std::invalid_argument for an unknown key or unparsable value. Does not validate ranges.
void set_parameter(Scheme& scheme, std::string_view key, std::string_view value);

// Papers and equations of the chosen variant, one line.
std::string describe(const Scheme& scheme);

// Enum names (snake_case, as in the declarations above); parse_* throws std::invalid_argument
// listing the allowed names.
std::string_view to_string(SmoothingMode mode);
std::string_view to_string(MomentumForm form);
std::string_view to_string(ViscosityForm form);
std::string_view to_string(ViscositySwitch type);
std::string_view to_string(PairKernel kernel);
PairKernel parse_pair_kernel(std::string_view name);
SmoothingMode parse_smoothing_mode(std::string_view name);
MomentumForm parse_momentum_form(std::string_view name);
ViscosityForm parse_viscosity_form(std::string_view name);
ViscositySwitch parse_viscosity_switch(std::string_view name);

}  // namespace shockbench::solver
