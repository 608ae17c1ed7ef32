#pragma once
// Density sums of one particle over its cached neighbours, and the grad-h smoothing-length solve
// (Price 2012 sec. 2.6; Springel & Hernquist 2002): find h with
//   rho_sum(h) = rho_h(h),   rho_sum(h) = sum_j m_j W(r_ij, h) (self included),
//   rho_h(h) = m_i (eta/h)^d,
// by Newton-Raphson on F = ln(rho_sum/rho_h) as a function of ln h (F' = d Omega at the root),
// safeguarded by bisection (the rtsafe rule: bisect when the Newton step leaves the bracket or
// does not halve the previous step), until |h (rho_sum/m)^(1/d) / eta - 1| <= tolerance. The
// grad-h term is
//   Omega_i = 1 - (dh/drho) sum_j m_j dW_ij(h_i)/dh = 1 + h/(d rho) sum_j m_j dW_ij/dh.
// Plain functions on a per-thread neighbour cache, free of threading and particle storage.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

// Number of independent components of curl v: 0 in 1D, 1 (z) in 2D, 3 in 3D.
template <int Dim>
inline constexpr int curl_components = Dim == 3 ? 3 : (Dim == 2 ? 1 : 0);

// x^Dim for the powers of h in kernel normalisations.
template <int Dim>
constexpr double pow_dim(double x) {
  if constexpr (Dim == 1) return x;
  if constexpr (Dim == 2) return x * x;
  return x * x * x;
}

// (v_ij x x_hat_ij): its z component in 2D, the vector in 3D.
template <int Dim>
std::array<double, curl_components<Dim>> cross_components(const Vec<Dim>& a, const Vec<Dim>& b) {
  if constexpr (Dim == 3) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  } else if constexpr (Dim == 2) {
    return {a[0] * b[1] - a[1] * b[0]};
  } else {
    return {};
  }
}

// The neighbours of one particle i that lie within its list's reach, in structure-of-arrays form
// so the repeated sums of the h iteration are tight (vectorised) loops. Reused between particles
// and calls: it allocates only when a particle has more neighbours than any before.
// How many candidates ahead the neighbour loops prefetch.
inline constexpr std::size_t kPrefetchAhead = 6;

template <int Dim>
struct NeighbourCache {
  std::vector<double> r;                                     // |x_ij|
  std::vector<double> m;                                     // m_j
  std::vector<double> vr;                                    // v_ij . x_hat_ij (0 for r = 0)
  std::array<std::vector<double>, curl_components<Dim>> vc;  // (v_ij x x_hat_ij) components
  std::size_t size = 0;
  // The sums run over [0, padded): size rounded up to kLanes, the slots beyond size massless
  // (r = 0, m = 0, v terms 0: every term is m_j times a finite value), so the 8-wide loop has no
  // remainder.
  static constexpr std::size_t kLanes = 8;
  std::size_t padded = 0;

  // Makes room for `count` entries (and the padding) and clears.
  void reserve(std::size_t count) {
    size = 0;
    padded = 0;
    count += kLanes;
    if (count <= r.size()) return;
    const std::size_t capacity = std::max<std::size_t>(64, 2 * count);
    r.resize(capacity);
    m.resize(capacity);
    vr.resize(capacity);
    for (auto& c : vc) c.resize(capacity);
  }

  // Fills the cache with the candidates j of particle i (position xi, velocity vi) closer than
  // sqrt(reach2), in two passes. The first reads x_j, v_j and m_j of every candidate (scalar: the
  // neighbours lie scattered in memory), writes |x_ij|^2, m_j, v_ij . x_ij and v_ij x x_ij, and
  // keeps the ones within reach branch-free: every candidate is written at slot n, and n
  // advances only for a kept one (about a tenth of a skin list falls outside its own particle's
  // reach, in no predictable order). The second takes the square roots and divides by r over
  // contiguous arrays, where they vectorise.
  template <typename Separation>
  void fill(const Vec<Dim>& xi, const Vec<Dim>& vi, std::span<const std::uint32_t> candidates,
            const Vec<Dim>* x, const Vec<Dim>* v, const double* mass, double reach2,
            const Separation& separation) {
    reserve(candidates.size());
    double* const rs = r.data();
    double* const ms = m.data();
    double* const vrs = vr.data();
    std::array<double*, curl_components<Dim>> vcs{};
    for (int k = 0; k < curl_components<Dim>; ++k) vcs[k] = vc[k].data();
    std::size_t n = 0;
    const std::size_t count = candidates.size();
    for (std::size_t c = 0; c < count; ++c) {
      // The candidates lie scattered over a few cell rows: ask for their lines a few ahead.
      if (c + kPrefetchAhead < count) {
        const std::uint32_t ahead = candidates[c + kPrefetchAhead];
        __builtin_prefetch(&x[ahead]);
        __builtin_prefetch(&v[ahead]);
        __builtin_prefetch(&mass[ahead]);
      }
      const std::uint32_t j = candidates[c];
      const Vec<Dim> x_ij = separation(xi, x[j]);
      const Vec<Dim> v_ij = vi - v[j];
      const double r2 = x_ij.squaredNorm();
      const auto cross = cross_components<Dim>(v_ij, x_ij);
      rs[n] = r2;
      ms[n] = mass[j];
      vrs[n] = v_ij.dot(x_ij);
      for (int k = 0; k < curl_components<Dim>; ++k) vcs[k][n] = cross[k];
      n += r2 < reach2 ? 1 : 0;
    }
    // The curl components as three pointers (unused ones alias the first; 1D has none).
    double* vc_k[3] = {nullptr, nullptr, nullptr};
    if constexpr (curl_components < Dim >> 0) {
      for (int k = 0; k < 3; ++k) vc_k[k] = vcs[k < curl_components<Dim> ? k : 0];
    }
    double* const vc0 = vc_k[0];
    double* const vc1 = vc_k[1];
    double* const vc2 = vc_k[2];
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const double rk = std::sqrt(rs[k]);
      const double r_inv = rk > 0.0 ? 1.0 / rk : 0.0;
      rs[k] = rk;
      vrs[k] *= r_inv;
      if constexpr (curl_components < Dim >> 0) vc0[k] *= r_inv;
      if constexpr (curl_components < Dim >> 1) vc1[k] *= r_inv;
      if constexpr (curl_components < Dim >> 2) vc2[k] *= r_inv;
    }
    size = n;
    padded = (n + kLanes - 1) / kLanes * kLanes;
    for (std::size_t k = n; k < padded; ++k) {
      rs[k] = 0.0;
      ms[k] = 0.0;
      vrs[k] = 0.0;
      for (int c = 0; c < curl_components<Dim>; ++c) vcs[c][k] = 0.0;
    }
  }
};

// Kernel sums of particle i at smoothing length h, the self-contribution included.
template <int Dim>
struct DensitySums {
  double rho = 0.0;      // sum_j m_j W_ij(h)
  double drho_dh = 0.0;  // sum_j m_j dW_ij(h)/dh
  double div = 0.0;      // sum_j m_j dW/dr(r_ij, h) v_ij . x_hat_ij   (= -rho Omega div v)
  std::array<double, curl_components<Dim>> curl{};  // sum_j m_j dW/dr (v_ij x x_hat_ij)

  double omega(double h) const { return 1.0 + h * drho_dh / (Dim * rho); }
  // SPH velocity divergence and |curl v| (Monaghan 1992; with Omega, Price 2012 sec. 3).
  double div_v(double omega_i) const { return -div / (omega_i * rho); }
  double curl_v(double omega_i) const {
    double s = 0.0;
    for (double c : curl) s += c * c;
    return std::sqrt(s) / (omega_i * rho);
  }
};

template <typename K, int Dim>
DensitySums<Dim> density_sums(const NeighbourCache<Dim>& cache, double m_self, double h) {
  const double h_inv = 1.0 / h;
  const double f0 = K::f(0.0);
  // Separate vector accumulators (omp simd reduction): summed in order, the eight lanes' terms
  // were added one by one, a chain of dependent additions that took most of the loop's time.
  double rho = 0.0, dh = 0.0, div = 0.0, c0 = 0.0, c1 = 0.0, c2 = 0.0;
  const std::size_t n = cache.padded;
  const double* r = cache.r.data();
  const double* m = cache.m.data();
  const double* vr = cache.vr.data();
  const double* vc[3] = {vr, vr, vr};  // the components curl v has; the others alias vr, unread
  for (int c = 0; c < curl_components<Dim>; ++c) vc[c] = cache.vc[c].data();
  const double* const vc0 = vc[0];
  const double* const vc1 = vc[1];
  const double* const vc2 = vc[2];
#pragma omp simd reduction(+ : rho, dh, div, c0, c1, c2)
  for (std::size_t k = 0; k < n; ++k) {
    const double q = r[k] * h_inv;
    const double f = K::f(q);
    const double df = K::df(q);
    rho += m[k] * f;
    dh += m[k] * (Dim * f + q * df);
    const double g = m[k] * df;
    div += g * vr[k];
    if constexpr (curl_components < Dim >> 0) c0 += g * vc0[k];
    if constexpr (curl_components < Dim >> 1) c1 += g * vc1[k];
    if constexpr (curl_components < Dim >> 2) c2 += g * vc2[k];
  }
  const std::array<double, 3> curl{c0, c1, c2};
  const double w_norm = K::sigma * pow_dim<Dim>(h_inv);  // W = w_norm f(q)
  const double g_norm = w_norm * h_inv;                  // dW/dr = g_norm f'(q)
  DensitySums<Dim> s;
  s.rho = w_norm * (rho + m_self * f0);
  s.drho_dh = -g_norm * (dh + m_self * Dim * f0);  // dW/dh = -g_norm (d f + q f')
  s.div = g_norm * div;
  for (int c = 0; c < curl_components<Dim>; ++c) s.curl[c] = g_norm * curl[c];
  return s;
}

// ln(1 + x) and exp(y), by their series for the small arguments of a nearly converged h
// iteration (relative error < 1e-10 for |x|, |y| < 0.01), else the library functions. They only
// choose the next iterate; convergence is tested on rho_sum/rho_h itself.
inline double log_1p(double x) {
  if (std::abs(x) < 0.01) return x * (1.0 - x * (0.5 - x * (1.0 / 3.0 - 0.25 * x)));
  return std::log1p(x);
}
inline double exp_small(double y) {
  if (std::abs(y) < 0.01) return 1.0 + y * (1.0 + y * (0.5 + y * (1.0 / 6.0 + y / 24.0)));
  return std::exp(y);
}

enum class SmoothingStatus : unsigned char {
  converged,     // h (rho_sum/m)^(1/d) = eta to the relative tolerance
  out_of_reach,  // the root lies beyond h_max: the neighbour list must be rebuilt wider
  unconverged,   // iteration limit reached
};

// The first guess of the h iteration after dt (> 0) since the last pass, from that pass's h,
// div v and d(div v)/dt: h follows rho^(-1/d) and d ln rho/dt = -div v, so
//   ln h(t + dt) = ln h(t) + dt (div v + dt/2 d(div v)/dt) / d,
// div v taken at the middle of the interval. The previous h alone is off by the step's
// compression (~1e-3) and needs two density sums to reach the tolerance; with this guess most
// particles converge on the first (wind tunnel at 1/40: 1.91 sums per particle and pass, 1.45
// with it). It only chooses the start: the safeguarded iteration decides the root.
template <int Dim>
double predicted_h(double h, double div_v, double ddiv_v_dt, double dt) {
  if (!(dt > 0.0)) return h;
  return h * exp_small(dt * (div_v + 0.5 * dt * ddiv_v_dt) / Dim);
}

template <int Dim>
struct SmoothingSolution {
  double h = 0.0;         // converged h; for out_of_reach an estimate of the h needed (> h_max)
  DensitySums<Dim> sums;  // at h (not meaningful for out_of_reach)
  int iterations = 0;     // density sums evaluated
  int bisections = 0;     // steps that fell back to bisection
  SmoothingStatus status = SmoothingStatus::unconverged;
};

// Solves for h of a particle of mass m_self. h0 > 0 is the initial guess; h_max the largest h the
// cache is complete for (reach / support; +infinity if the cache holds every neighbour).
template <typename K, int Dim>
SmoothingSolution<Dim> solve_smoothing_length(const NeighbourCache<Dim>& cache, double m_self,
                                              double h0, double h_max, double eta, double tolerance,
                                              int max_iterations) {
  const double eta_d = pow_dim<Dim>(eta);
  double lo = 0.0;         // f(lo) < 0 (h too small) once set; f(0+) < 0 for any sensible eta
  double hi = h_max;       // upper end of the search interval
  bool bracketed = false;  // true once f(hi) > 0 is known
  double h = h0 > 0.0 ? std::min(h0, h_max) : (std::isfinite(h_max) ? 0.5 * h_max : 1.0);
  double dx_old = std::numeric_limits<double>::infinity();
  SmoothingSolution<Dim> out;
  for (int it = 1; it <= max_iterations; ++it) {
    const DensitySums<Dim> s = density_sums<K, Dim>(cache, m_self, h);
    const double rho_h = m_self * eta_d / pow_dim<Dim>(h);
    out.h = h;
    out.sums = s;
    out.iterations = it;
    // h (rho_sum/m)^(1/d) / eta = (rho_sum/rho_h)^(1/d) = (1 + x)^(1/d); for |x| <= 0.9 d tol
    // (tol <= 0.01) its distance from 1 is below tol, without a pow per iteration.
    const double x = s.rho / rho_h - 1.0;
    if (std::abs(x) <= 0.9 * Dim * tolerance) {
      out.status = SmoothingStatus::converged;
      return out;
    }
    // Newton on F(ln h) = ln(rho_sum/rho_h): dF/d ln h = h rho'/rho + d (= d Omega). ln rho_h is
    // linear in ln h and rho_sum nearly constant, so F is nearly linear: from a step-sized error
    // of h (1e-3) one step reaches ~1e-7, where Newton in h itself (curvature (d+1)/2h) needs two.
    const double F = log_1p(x);
    const double dF = h * s.drho_dh / s.rho + Dim;
    const double newton =
        dF > 0.0 ? h * exp_small(-F / dF) : std::numeric_limits<double>::quiet_NaN();
    if (x < 0.0) {
      lo = h;
      if (h >= h_max) {
        // Even the widest h the list allows has too few neighbours.
        const double from_density = eta * std::pow(m_self / s.rho, 1.0 / Dim);
        out.h = std::isfinite(newton) ? std::max(newton, from_density) : from_density;
        out.status = SmoothingStatus::out_of_reach;
        return out;
      }
    } else {
      hi = h;
      bracketed = true;
    }
    double next;
    if (std::isfinite(newton) && newton > lo && newton < hi
        && std::abs(newton - h) <= 0.5 * std::abs(dx_old)) {
      next = newton;
    } else if (std::isfinite(newton) && newton >= hi && !bracketed) {
      next = h_max;  // probe the edge of the list's reach: decides out_of_reach in one step
    } else {
      ++out.bisections;
      next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * h;
    }
    dx_old = next - h;
    h = next;
  }
  out.status = SmoothingStatus::unconverged;
  return out;
}

}  // namespace shockbench::solver
