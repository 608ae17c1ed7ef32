// Direct quadrature of the curvilinear kernels (docs/method.md sec. 10). The integrands are
// polynomials in q on each piece of the profile, so every integral is split at the breakpoints
// and each piece is integrated by 16-point Gauss-Legendre: exact for the spherical kernel, and
// for the cylindrical one exponentially convergent in the smooth q(psi).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "kernels/gauss_legendre.hpp"

#include <shockbench/solver/kernels/curvilinear_integrals.hpp>

namespace shockbench::solver {

namespace {

constexpr double pi = std::numbers::pi;

const kernels::GaussLegendre<16>& gauss() {
  static const kernels::GaussLegendre<16> rule;
  return rule;
}

// Three integrals computed together (a value and its two partial derivatives).
struct Triple {
  double a = 0.0, b = 0.0, c = 0.0;
};
Triple operator+(Triple x, Triple y) {
  return {x.a + y.a, x.b + y.b, x.c + y.c};
}
Triple operator*(double s, Triple x) {
  return {s * x.a, s * x.b, s * x.c};
}

// Number of halvings toward an end whose nearest complex singularity is `scale` away, so the
// smallest panel is a quarter of that distance; 0 when the singularity is farther than the piece.
int halvings(double length, double scale) {
  if (!(scale > 0.0) || scale >= length) return 0;
  return std::min(60, static_cast<int>(std::ceil(std::log2(4.0 * length / scale))));
}

// Integral of g over [a, b] on panels that halve toward an end with a nearby complex
// singularity of the integrand (scale_a, scale_b > 0; 0 for none): the cylindrical integrand
// sqrt(u^2 + c y^2) is near-singular at y = 0 when u is small, and Gauss-Legendre on panels
// graded toward it keeps full accuracy down to u -> 0.
template <typename G>
Triple graded(G&& g, double a, double b, double scale_a, double scale_b) {
  if (b <= a) return {};
  const double length = b - a;
  const int na = halvings(length, scale_a), nb = halvings(length, scale_b);
  if (na > 0 && nb > 0) {
    const double mid = 0.5 * (a + b);
    return graded(g, a, mid, scale_a, 0.0) + graded(g, mid, b, 0.0, scale_b);
  }
  Triple sum{};
  if (na == 0 && nb == 0) return gauss().integrate(g, a, b);
  const int n = std::max(na, nb);
  // Panel edges at distance length * 2^-k from the graded end, k = n, ..., 0.
  double near_edge = 0.0;
  for (int k = n; k >= 0; --k) {
    const double far_edge = length * std::ldexp(1.0, -k);
    if (na > 0) {
      sum = sum + gauss().integrate(g, a + near_edge, a + far_edge);
    } else {
      sum = sum + gauss().integrate(g, b - far_edge, b - near_edge);
    }
    near_edge = far_edge;
  }
  return sum;
}

// Cut points strictly inside (0, end), sorted, with 0 and end added.
std::vector<double> with_ends(std::vector<double> cuts, double end) {
  cuts.push_back(0.0);
  cuts.push_back(end);
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

// Spherical: with q = u + (v - u) t, the mean m of F'(q) = q f(q) over t in [0, 1] and its
// partials m_u = integral F''(q) (1 - t) dt, m_v = integral F''(q) t dt, F'' = f + q f'. Then
// K = 8 pi m / (u + v) has no cancellation as v -> u.
CurvilinearValue spherical(const RadialProfile& p, double u, double v) {
  if (u + v == 0.0) return {4.0 * pi * p.f(0.0), 0.0, 0.0};
  std::vector<double> cuts;
  if (v != u) {
    for (const double b : p.breakpoints) {
      const double t = (b - u) / (v - u);
      if (t > 0.0 && t < 1.0) cuts.push_back(t);
    }
  }
  cuts = with_ends(std::move(cuts), 1.0);
  const auto integrand = [&](double t) {
    const double q = u + (v - u) * t;
    if (q >= p.support) return Triple{};
    const double f = p.f(q), d2 = f + q * p.df(q);
    return Triple{q * f, d2 * (1.0 - t), d2 * t};
  };
  Triple m{};
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    m = m + gauss().integrate(integrand, cuts[k], cuts[k + 1]);
  }
  const double sum = u + v;
  return {8.0 * pi * m.a / sum, 8.0 * pi * (m.b / sum - m.a / (sum * sum)),
          8.0 * pi * (m.c / sum - m.a / (sum * sum))};
}

// Cylindrical: 4 integral over psi in [0, pi/2] of f(Q), Q^2 = u^2 cos^2 + v^2 sin^2, and of
// f'(Q) dQ/du, f'(Q) dQ/dv, split where Q crosses a breakpoint.
CurvilinearValue cylindrical(const RadialProfile& p, double u, double v) {
  if (u == 0.0 && v == 0.0) return {2.0 * pi * p.f(0.0), 0.0, 0.0};
  std::vector<double> cuts;
  for (const double b : p.breakpoints) {
    if ((b - u) * (b - v) < 0.0) {
      // tan^2 psi_b = (b^2 - u^2) / (v^2 - b^2), well conditioned at both ends.
      cuts.push_back(std::atan2(std::sqrt(std::abs((b - u) * (b + u))),
                                std::sqrt(std::abs((v - b) * (v + b)))));
    }
  }
  cuts = with_ends(std::move(cuts), 0.5 * pi);
  const auto integrand = [&](double psi) {
    const double c = std::cos(psi), s = std::sin(psi);
    const double q = std::sqrt(u * u * c * c + v * v * s * s);
    if (q >= p.support) return Triple{};
    const double slope = q > 0.0 ? p.df(q) / q : 0.0;
    return Triple{p.f(q), slope * u * c * c, slope * v * s * s};
  };
  // Q^2 vanishes at psi = +-i u / sqrt(v^2 - u^2) (near 0) when v > u, and near pi/2 when v < u.
  const double gap = std::sqrt(std::abs((v - u) * (v + u)));
  const double scale_0 = v > u && u > 0.0 ? u / gap : 0.0;
  const double scale_end = u > v && v > 0.0 ? v / gap : 0.0;
  Triple sum{};
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    sum = sum
          + graded(integrand, cuts[k], cuts[k + 1], k == 0 ? scale_0 : 0.0,
                   k + 2 == cuts.size() ? scale_end : 0.0);
  }
  return {4.0 * sum.a, 4.0 * sum.b, 4.0 * sum.c};
}

void check_dimension(int cartesian_dim) {
  if (cartesian_dim != 2 && cartesian_dim != 3) {
    throw std::invalid_argument("curvilinear kernel: the Cartesian dimension must be 2 or 3");
  }
}

}  // namespace

CurvilinearValue curvilinear_integral(const RadialProfile& profile, int cartesian_dim, double u,
                                      double v) {
  check_dimension(cartesian_dim);
  return cartesian_dim == 3 ? spherical(profile, u, v) : cylindrical(profile, u, v);
}

CurvilinearValue curvilinear_far_limit(const RadialProfile& p, int cartesian_dim, double u) {
  check_dimension(cartesian_dim);
  if (u >= p.support) return {};
  if (cartesian_dim == 3) {
    // 8 pi integral_u^s q f(q) dq.
    std::vector<double> cuts{u};
    for (const double b : p.breakpoints) {
      if (b > u) cuts.push_back(b);
    }
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      sum += gauss()
                 .integrate(
                     [&](double q) {
                       return Triple{q * p.f(q), 0.0, 0.0};
                     },
                     cuts[k], cuts[k + 1])
                 .a;
    }
    return {8.0 * pi * sum, -8.0 * pi * u * p.f(u), 0.0};
  }
  // 4 integral_0^sqrt(s^2 - u^2) f(Q) dy, Q = sqrt(u^2 + y^2), split where Q crosses a breakpoint.
  std::vector<double> cuts{0.0};
  for (const double b : p.breakpoints) {
    if (b > u) cuts.push_back(std::sqrt((b - u) * (b + u)));
  }
  const auto integrand = [&](double y) {
    const double q = std::sqrt(u * u + y * y);
    if (q >= p.support) return Triple{};
    return Triple{p.f(q), q > 0.0 ? p.df(q) * u / q : 0.0, 0.0};
  };
  Triple sum{};
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    sum = sum + graded(integrand, cuts[k], cuts[k + 1], k == 0 ? u : 0.0, 0.0);
  }
  return {4.0 * sum.a, 4.0 * sum.b, 0.0};
}

}  // namespace shockbench::solver
