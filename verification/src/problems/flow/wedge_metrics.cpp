#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "problems/flow/shock_fronts.hpp"

#include <shockbench/reference/oblique_shock.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {

namespace ref = shockbench::reference;

nlohmann::json wedge_metrics(const FlowGeometry& g, const solver::ParticleSet<2>& p,
                             std::size_t n) {
  nlohmann::json m = nlohmann::json::object();
  const double h = std::accumulate(p.h.begin(), p.h.begin() + std::ptrdiff_t(n), 0.0) / double(n);
  const double d = g.spacing;
  const ref::ObliqueShock os(g.mach, g.gamma);
  const double theta = ref::radians(g.theta_deg);
  m["mach"] = g.mach;
  m["theta_deg"] = g.theta_deg;
  m["theta_max_deg"] = ref::degrees(os.theta_max());
  m["theta_over_theta_max"] = theta / os.theta_max();  // > 1: no attached oblique shock
  m["mean_h"] = h;
  m["x_ramp"] = g.x_ramp;  // the tip, where the exact shock starts (drawn on the report's map)
  if (theta > os.theta_max()) {
    // No attached oblique shock: a bow shock stands off the ramp's foot.
    m["detached"] = true;
    const double rho2n = g.rho1 * ref::normal_shock(g.mach, g.gamma).rho2_rho1;
    const auto band = fronts::band_profile(p, n, p.rho, 0.0, 2 * d, 0.0, g.x_ramp, d);
    const double x_s = fronts::first_rise(band, 0.5 * (g.rho1 + rho2n));
    // NaN: the shock reached the inflow face (no rise left of the ramp's foot).
    m["standoff"] = std::isfinite(x_s) ? g.x_ramp - x_s : -1.0;
    m["standoff_reached_inflow"] = !std::isfinite(x_s) || x_s < 2 * d;
    return m;
  }
  m["detached"] = false;
  const double beta_exact = os.beta_from_theta(theta);
  const ref::ObliqueShockState exact = os.state_from_beta(beta_exact);
  const double rho2 = g.rho1 * exact.rho2_rho1;
  const double threshold = 0.5 * (g.rho1 + rho2);

  // Fronts in the steady region.
  const double keep = std::max(0.1, 5 * h);
  const double x_end = g.length - keep;
  const double y_top = std::min(g.height - keep, (x_end - g.x_ramp) * std::tan(beta_exact));
  std::vector<double> ys, xs;
  for (double y = keep; y + d <= y_top; y += d) {
    const auto band = fronts::band_profile(p, n, p.rho, y, y + 2 * d, 0.0, x_end, d);
    const double x = fronts::first_rise(band, threshold);
    if (std::isfinite(x)) {
      ys.push_back(y + d);
      xs.push_back(x);
    }
  }
  m["front_points"] = ys.size();
  if (ys.size() < 3) {
    m["beta_deg"] = 0.0;
    m["beta_error_deg"] = 90.0;
    m["beta_exact_deg"] = ref::degrees(beta_exact);
    return m;
  }
  // Least squares x = a + b y.
  const double k = double(ys.size());
  const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / k;
  const double mx = std::accumulate(xs.begin(), xs.end(), 0.0) / k;
  double syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    syy += (ys[i] - my) * (ys[i] - my);
    sxy += (ys[i] - my) * (xs[i] - mx);
  }
  const double b = sxy / syy, a = mx - b * my;
  double residual = 0.0;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    residual += std::pow(xs[i] - (a + b * ys[i]), 2);
  }
  const double beta = std::atan2(1.0, b);
  m["beta_deg"] = ref::degrees(beta);
  m["beta_exact_deg"] = ref::degrees(beta_exact);
  m["beta_error_deg"] = ref::degrees(beta - beta_exact);
  m["front_fit_x_at_floor"] = a;  // where the fitted front meets y = 0 (the tip: x_ramp)
  m["front_fit_rms"] = std::sqrt(residual / k);
  m["front_y_range"] = {ys.front(), ys.back()};

  // Plateau between the fitted shock and the ramp.
  const double sin_t = std::sin(theta), cos_t = std::cos(theta);
  const double norm_s = std::sqrt(1.0 + b * b);
  double sum_p = 0.0, sum_rho = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.x[i][0], y = p.x[i][1];
    if (x > g.length - 3 * h || y > g.height - 3 * h) continue;
    const double above_ramp = (y * cos_t - (x - g.x_ramp) * sin_t);  // distance from the ramp
    const double behind_shock = (x - (a + b * y)) / norm_s;          // distance from the shock
    if (above_ramp < 3 * h || behind_shock < 3 * h) continue;
    sum_p += p.p[i];
    sum_rho += p.rho[i];
    ++count;
  }
  m["plateau_particles"] = count;
  const double p_ratio = count ? sum_p / double(count) / g.p1 : 0.0;
  const double rho_ratio = count ? sum_rho / double(count) / g.rho1 : 0.0;
  m["p2_p1"] = p_ratio;
  m["p2_p1_exact"] = exact.p2_p1;
  m["p2_p1_error"] = p_ratio / exact.p2_p1 - 1.0;
  m["rho2_rho1"] = rho_ratio;
  m["rho2_rho1_exact"] = exact.rho2_rho1;
  m["rho2_rho1_error"] = rho_ratio / exact.rho2_rho1 - 1.0;
  return m;
}

}  // namespace shockbench::verification
