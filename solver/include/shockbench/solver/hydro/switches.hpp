#pragma once
// Artificial-viscosity switches: per-particle functions and their driver. The switch state lives
// in ParticleSet: alpha (alpha_i), dalpha_dt (Morris-Monaghan rate), and the inputs div_v,
// curl_v, ddiv_v_dt set by the density pass. Call order in a step:
//   density -> equation of state -> update_switches -> (copy ghost fields) -> forces,
// and advance_alpha wherever the integrator advances u (Morris-Monaghan only).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>

namespace shockbench::solver {

// Balsara 1995 shear limiter f = |div v| / (|div v| + |curl v| + eps' c/h), in [0, 1]: 0 for pure
// shear, -> 1 for pure compression.
inline double balsara_factor(double div_v, double curl_v, double c, double h, double eps) {
  const double a = std::abs(div_v);
  const double denominator = a + std::abs(curl_v) + eps * c / h;
  return denominator > 0.0 ? a / denominator : 1.0;
}

// Morris & Monaghan 1997 with the (alpha_max - alpha) source factor (Rosswog et al. 2000):
//   dalpha/dt = -(alpha - alpha_min)/tau + max(-div v, 0)(alpha_max - alpha),  tau = h/(sigma c).
inline double morris_monaghan_rate(double alpha, double div_v, double c, double h,
                                   const Scheme& s) {
  return -(alpha - s.alpha_min) * s.switch_decay * c / h
         + std::max(-div_v, 0.0) * (s.alpha_max - alpha);
}

// Cullen & Dehnen 2010 update of alpha_i over a time dt, simplified as SWIFT's SPHENIX and
// Phantom (Price et al. 2018) do: the shock indicator is A = xi max(-d(div v)/dt, 0) with
// d(div v)/dt from the density pass's backward difference and the limiter
// xi = max(-div v, 0)^2 / (max(-div v, 0)^2 + |curl v|^2) in place of CD2010's R_i/shear-matrix
// limiter; v_sig,i is taken as c_i (as Phantom does). CD2010 measure h as the kernel's support
// radius, H = support h here:
//   alpha_loc = alpha_max H^2 A / (c^2 + H^2 A);
//   alpha <- alpha_loc if alpha < alpha_loc, else alpha_loc + (alpha - alpha_loc) exp(-dt/tau),
//   tau = H / (2 sigma c)  (sigma = switch_decay, CD2010's l);  finally clamped to
//   [alpha_min, alpha_max].
inline double cullen_dehnen_alpha(double alpha, double div_v, double ddiv_v_dt, double curl_v,
                                  double c, double h, double dt, double support, const Scheme& s) {
  const double compression = std::max(-div_v, 0.0);
  const double c2 = compression * compression;
  const double shear2 = curl_v * curl_v;
  const double xi = c2 + shear2 > 0.0 ? c2 / (c2 + shear2) : 1.0;
  const double a = xi * std::max(-ddiv_v_dt, 0.0);
  const double H = support * h;
  const double source = H * H * a;
  const double alpha_loc = source > 0.0 ? s.alpha_max * source / (c * c + source) : 0.0;
  double next;
  if (alpha < alpha_loc) {
    next = alpha_loc;
  } else {
    next = alpha_loc + (alpha - alpha_loc) * std::exp(-2.0 * s.switch_decay * c * dt / H);
  }
  return std::clamp(next, s.alpha_min, s.alpha_max);
}

// Brings the switch state of active particles up to date after the density pass and the
// equation of state, dt being the time since the previous call (0 on the first):
//   none            alpha_i = alpha, dalpha_dt = 0
//   balsara         alpha_i = alpha f_i (the effective value, for output), dalpha_dt = 0
//   morris_monaghan dalpha_dt = morris_monaghan_rate (alpha_i is advanced by advance_alpha)
//   cullen_dehnen   alpha_i = cullen_dehnen_alpha(..., dt), dalpha_dt = 0
// `only`: those particles alone (empty: i < n_active); `dt_each`: each particle's own time since
// its previous call, indexed like the particles (individual time steps; empty: dt).
template <int Dim>
void update_switches(ParticleSet<Dim>& p, std::size_t n_active, double dt, const Scheme& s,
                     std::span<const std::uint32_t> only = {},
                     std::span<const double> dt_each = {}) {
  const double support = support_of(s.kernel);
  const auto n = static_cast<std::ptrdiff_t>(only.empty() ? n_active : only.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::size_t i = only.empty() ? std::size_t(k) : only[std::size_t(k)];
    const double dt_i = dt_each.empty() ? dt : dt_each[i];
    double alpha = p.alpha[i];
    double rate = 0.0;
    switch (s.viscosity_switch) {
      case ViscositySwitch::none:
        alpha = s.alpha;
        break;
      case ViscositySwitch::balsara:
        alpha =
            s.alpha * balsara_factor(p.div_v[i], p.curl_v[i], p.cs[i], p.h[i], s.balsara_epsilon);
        break;
      case ViscositySwitch::morris_monaghan:
        rate = morris_monaghan_rate(alpha, p.div_v[i], p.cs[i], p.h[i], s);
        break;
      case ViscositySwitch::cullen_dehnen:
        alpha = cullen_dehnen_alpha(alpha, p.div_v[i], p.ddiv_v_dt[i], p.curl_v[i], p.cs[i], p.h[i],
                                    dt_i, support, s);
        break;
    }
    p.alpha[i] = alpha;
    p.dalpha_dt[i] = rate;
  }
}

// alpha_i += dt dalpha_dt, clamped to [alpha_min, alpha_max]; Morris-Monaghan only (else no-op).
template <int Dim>
void advance_alpha(ParticleSet<Dim>& p, std::size_t n_active, double dt, const Scheme& s) {
  if (s.viscosity_switch != ViscositySwitch::morris_monaghan) return;
  for (std::size_t i = 0; i < n_active; ++i) {
    p.alpha[i] = std::clamp(p.alpha[i] + dt * p.dalpha_dt[i], s.alpha_min, s.alpha_max);
  }
}

// Sets alpha_i of particles [0, n) to the scheme's initial value, alpha clamped to
// [alpha_min, alpha_max] for a time-dependent switch; dalpha_dt = 0.
template <int Dim>
void initialise_switches(ParticleSet<Dim>& p, std::size_t n, const Scheme& s) {
  const bool evolving = s.viscosity_switch == ViscositySwitch::morris_monaghan
                        || s.viscosity_switch == ViscositySwitch::cullen_dehnen;
  const double alpha = evolving ? std::clamp(s.alpha, s.alpha_min, s.alpha_max) : s.alpha;
  for (std::size_t i = 0; i < n; ++i) {
    p.alpha[i] = alpha;
    p.dalpha_dt[i] = 0.0;
  }
}

}  // namespace shockbench::solver
