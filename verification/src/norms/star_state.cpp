#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <shockbench/verification/norms/star_state.hpp>

namespace shockbench::verification {

using reference::JumpKind;

StarState star_state(std::span<const double> x, std::span<const double> rho,
                     std::span<const double> p, std::span<const double> u,
                     std::span<const double> h, const std::vector<reference::Jump>& jumps,
                     double t) {
  const std::size_t n = x.size();
  if (rho.size() != n || p.size() != n || u.size() != n || h.size() != n || n == 0) {
    throw std::invalid_argument(
        "star_state: x, rho, p, u and h must have one equal, non-zero size");
  }
  const auto contact = std::find_if(jumps.begin(), jumps.end(),
                                    [](const auto& j) { return j.kind == JumpKind::contact; });
  if (contact == jumps.end()) throw std::invalid_argument("star_state: the jumps have no contact");
  const auto shock =
      std::find_if(contact, jumps.end(), [](const auto& j) { return j.kind == JumpKind::shock; });
  if (shock == jumps.end()) {
    throw std::invalid_argument("star_state: no shock right of the contact");
  }
  // The diaphragm: where the contact, moving at the star velocity, started.
  const double x_diaphragm = contact->position - contact->left.u * t;
  // The left wave's end nearest the contact: a rarefaction's tail or a shock.
  double left_end = x_diaphragm;
  for (auto j = jumps.begin(); j != contact; ++j) left_end = j->position;

  StarState s;
  // The middle half of the plateau, and at least 3 h from either end: the corners of the
  // rarefaction tail and the contact's blip stay out at any resolution.
  const double mean_h = std::accumulate(h.begin(), h.end(), 0.0) / static_cast<double>(n);
  const double margin = std::max(0.25 * (contact->position - left_end), 3.0 * mean_h);
  s.window_lo = left_end + margin;
  s.window_hi = contact->position - margin;
  s.rho_exact = contact->left.rho;
  s.p_exact = contact->left.p;
  s.u_exact = contact->left.u;
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i] > s.window_lo && x[i] < s.window_hi) {
      s.rho += rho[i];
      s.p += p[i];
      s.u += u[i];
      ++s.particles;
    }
  }
  // No particle in the window (a run far too coarse for a plateau) leaves NaN, which fails
  // any gate on it.
  const double count =
      s.particles > 0 ? static_cast<double>(s.particles) : std::numeric_limits<double>::quiet_NaN();
  s.rho /= count;
  s.p /= count;
  s.u /= count;

  // The last downward crossing of the mean of the shock's two sides, interpolated linearly
  // between neighbouring particles in x; searched up to half the star region's width past the
  // exact shock, so a wall or another wave further right cannot be taken for it.
  const double threshold = 0.5 * (shock->left.rho + shock->right.rho);
  const double reach = shock->position + 0.5 * (shock->position - contact->position);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i] > contact->position && x[i] < reach) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  s.shock = contact->position;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::size_t a = order[k], b = order[k + 1];
    if (rho[a] > threshold && rho[b] <= threshold) {
      s.shock = x[a] + (rho[a] - threshold) / (rho[a] - rho[b]) * (x[b] - x[a]);
    }
  }
  s.shock_exact = shock->position;
  s.shock_travel = shock->position - x_diaphragm;
  return s;
}

}  // namespace shockbench::verification
