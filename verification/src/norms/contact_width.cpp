#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <shockbench/verification/norms/contact_width.hpp>

namespace shockbench::verification {

namespace {

// First x, scanning the sorted (x, rho) pairs from the left (from_left) or from the right, where
// rho falls below `level` (from the left) or rises above it (from the right), by linear
// interpolation between the two particles around the crossing. NaN if it never crosses.
double crossing(const std::vector<std::pair<double, double>>& xr, double level, bool from_left) {
  const std::size_t n = xr.size();
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t a = from_left ? k - 1 : n - k, b = from_left ? k : n - k - 1;
    const double ra = xr[a].second, rb = xr[b].second;
    const bool crosses = from_left ? (ra >= level && rb < level) : (ra <= level && rb > level);
    if (!crosses) continue;
    const double f = (level - ra) / (rb - ra);
    return xr[a].first + f * (xr[b].first - xr[a].first);
  }
  return std::nan("");
}

}  // namespace

ContactWidth contact_width(std::span<const double> x, std::span<const double> rho,
                           std::span<const double> h, const std::vector<reference::Jump>& jumps) {
  if (x.size() != rho.size() || x.size() != h.size()) {
    throw std::invalid_argument("contact width: x, rho and h differ in size");
  }
  const auto c = std::find_if(jumps.begin(), jumps.end(), [](const reference::Jump& j) {
    return j.kind == reference::JumpKind::contact;
  });
  if (c == jumps.end()) throw std::invalid_argument("contact width: no contact among the jumps");
  const double lo = c == jumps.begin() ? -INFINITY : 0.5 * (std::prev(c)->position + c->position);
  const double hi =
      std::next(c) == jumps.end() ? INFINITY : 0.5 * (c->position + std::next(c)->position);
  std::vector<std::pair<double, double>> xr;
  double sum_h = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] <= lo || x[i] >= hi) continue;
    xr.emplace_back(x[i], rho[i]);
    sum_h += h[i];
  }
  std::sort(xr.begin(), xr.end());
  ContactWidth out;
  out.x_exact = c->position;
  out.particles = xr.size();
  out.mean_h = xr.empty() ? 0.0 : sum_h / double(xr.size());
  // Oriented so that the density falls from left to right (Sod's contact does; a rising one is
  // negated). The 90% point is the first fall through it seen from the left plateau, the 10%
  // point the first rise through it seen from the right one: a wiggle inside the contact does
  // not shorten the width.
  const double sign = c->left.rho >= c->right.rho ? 1.0 : -1.0;
  for (auto& p : xr) p.second *= sign;
  const double right = sign * c->right.rho, jump = sign * (c->left.rho - c->right.rho);
  const double x90 = crossing(xr, right + 0.9 * jump, true);
  const double x10 = crossing(xr, right + 0.1 * jump, false);
  out.width = x10 - x90;
  out.centre = crossing(xr, right + 0.5 * jump, true);
  return out;
}

}  // namespace shockbench::verification
