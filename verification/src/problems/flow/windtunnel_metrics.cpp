#include <algorithm>
#include <cmath>
#include <numeric>

#include "problems/flow/shock_fronts.hpp"

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {
namespace {

// x of the steepest rise of the binned band density (a centred difference over two bins) in
// [x_lo, x_hi); NaN if the band is empty there.
double steepest_rise(const fronts::Band& b, double x_lo, double x_hi) {
  double best = 0.0, at = std::nan("");
  for (std::size_t k = 1; k + 1 < b.centre.size(); ++k) {
    if (b.centre[k] < x_lo || b.centre[k] >= x_hi) continue;
    if (!b.count[k - 1] || !b.count[k + 1]) continue;
    const double rise = b.mean[k + 1] - b.mean[k - 1];
    if (rise > best) {
      best = rise;
      at = b.centre[k];
    }
  }
  return at;
}

}  // namespace

nlohmann::json windtunnel_metrics(const FlowGeometry& g, const solver::ParticleSet<2>& p,
                                  std::size_t n) {
  namespace ref = shockbench::reference;
  nlohmann::json m = nlohmann::json::object();
  const double h = std::accumulate(p.h.begin(), p.h.begin() + std::ptrdiff_t(n), 0.0) / double(n);
  const double d = g.spacing;
  m["mean_h"] = h;
  m["corner_fix"] = g.corner_fix;

  // Stagnation in the step's lower corner.
  const double radius = 3 * g.h0;
  double sum_p = 0.0, sum_v = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if ((p.x[i] - solver::Vec<2>(g.step_x, 0.0)).norm() < radius) {
      sum_p += p.p[i];
      sum_v += p.v[i].norm();
      ++count;
    }
  }
  const double pitot = ref::rayleigh_pitot_ratio(g.mach, g.gamma);
  const double corner = count ? sum_p / double(count) / g.p1 : 0.0;
  m["corner_pressure"] = corner;  // mean p / p1 within 3 h0 of (step_x, 0)
  m["corner_pressure_exact"] = pitot;
  m["corner_pressure_error"] = corner / pitot - 1.0;
  m["corner_particles"] = count;
  m["corner_mean_speed"] = count ? sum_v / double(count) : 0.0;  // ~0 if stagnant

  // Bow shock on the floor ahead of the step.
  const double rho2n = g.rho1 * ref::normal_shock(g.mach, g.gamma).rho2_rho1;
  const auto floor = fronts::band_profile(p, n, p.rho, 0.0, 2 * d, 0.0, g.step_x, d);
  const double x_bow = fronts::first_rise(floor, 0.5 * (g.rho1 + rho2n));
  m["bow_shock_x"] = x_bow;
  m["bow_shock_standoff"] = g.step_x - x_bow;

  // Mach stem below the roof.
  const double stem_threshold = 1.5 * g.rho1;
  std::vector<double> ys, xs;
  for (double y = g.height - 2 * d; y > 0.5 * g.height; y -= d) {
    const auto band = fronts::band_profile(p, n, p.rho, y, y + 2 * d, 0.0, g.length, d);
    ys.push_back(y + d);
    xs.push_back(fronts::first_rise(band, stem_threshold));
  }
  double stem_height = 0.0;
  const double x_stem = xs.empty() ? std::nan("") : xs.front();
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (!std::isfinite(xs[k]) || std::abs(xs[k] - x_stem) > 2 * d) break;
    stem_height = g.height - ys[k] + d;
  }
  m["mach_stem_x"] = x_stem;
  m["mach_stem_height"] = stem_height;

  // Reflected shocks: steepest rises along the roof (behind the stem) and the step top.
  const auto roof =
      fronts::band_profile(p, n, p.rho, g.height - 2 * d, g.height, 0.0, g.length, 2 * d);
  m["reflected_shock_roof_x"] =
      steepest_rise(roof, (std::isfinite(x_stem) ? x_stem : g.step_x) + 0.2, g.length - 0.05);
  const double top = g.step_height;
  const auto step = fronts::band_profile(p, n, p.rho, top, top + 2 * d, g.step_x, g.length, 2 * d);
  m["reflected_shock_step_x"] = steepest_rise(step, g.step_x + 0.3, g.length - 0.05);

  // Entropy along the step top, x in [step_x + 0.05, step_x + 0.6], within 3 spacings of it.
  const double a1 = g.p1 / std::pow(g.rho1, g.gamma);
  const auto ns = ref::normal_shock(g.mach, g.gamma);
  double sum_a = 0.0;
  std::size_t na = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.x[i][0], y = p.x[i][1];
    if (y < top || y > top + 3 * d || x < g.step_x + 0.05 || x > g.step_x + 0.6) continue;
    sum_a += p.p[i] / std::pow(p.rho[i], g.gamma) / a1;
    ++na;
  }
  m["step_top_entropy"] = na ? sum_a / double(na) : 0.0;  // mean A / A1
  m["step_top_entropy_normal_shock"] = ns.p2_p1 / std::pow(ns.rho2_rho1, g.gamma);
  m["step_top_particles"] = na;
  return m;
}

}  // namespace shockbench::verification
