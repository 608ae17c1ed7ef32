#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/verification/norms/error_norms.hpp>

namespace shockbench::verification {

std::string_view to_string(Weighting w) {
  return w == Weighting::particle ? "particle" : "volume";
}

NormValues error_norms(std::span<const double> value, std::span<const double> exact,
                       std::span<const double> weight, std::span<const std::uint8_t> keep) {
  const std::size_t n = value.size();
  if (exact.size() != n || (!weight.empty() && weight.size() != n)
      || (!keep.empty() && keep.size() != n)) {
    throw std::invalid_argument("error_norms: value, exact, weight and mask sizes differ");
  }
  double sum_w = 0.0, sum_abs = 0.0, sum_sq = 0.0, max_abs = 0.0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep.empty() && !keep[i]) continue;
    const double w = weight.empty() ? 1.0 : weight[i];
    const double e = std::abs(value[i] - exact[i]);
    sum_w += w;
    sum_abs += w * e;
    sum_sq += w * e * e;
    max_abs = std::max(max_abs, e);
    ++used;
  }
  if (used == 0 || !(sum_w > 0)) {
    throw std::invalid_argument("error_norms: the mask leaves no particle (or zero total weight)");
  }
  return {sum_abs / sum_w, std::sqrt(sum_sq / sum_w), max_abs, used};
}

std::vector<double> volume_weights(std::span<const double> mass, std::span<const double> density) {
  if (mass.size() != density.size()) {
    throw std::invalid_argument("volume_weights: mass and density sizes differ");
  }
  std::vector<double> w(mass.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = mass[i] / density[i];
  return w;
}

std::vector<std::uint8_t> build_mask(std::span<const double> coordinate, std::span<const double> h,
                                     std::span<const double> jumps, const MaskSpec& spec) {
  if (coordinate.size() != h.size()) {
    throw std::invalid_argument("build_mask: coordinate and h sizes differ");
  }
  std::vector<std::uint8_t> keep(coordinate.size(), 1);
  for (std::size_t i = 0; i < coordinate.size(); ++i) {
    const double c = coordinate[i];
    if (spec.jump_window_h > 0) {
      for (double x : jumps) {
        if (std::abs(c - x) < spec.jump_window_h * h[i]) keep[i] = 0;
      }
    }
    if (spec.origin_window_h > 0 && std::abs(c) < spec.origin_window_h * h[i]) keep[i] = 0;
    if (spec.wall_window_h > 0) {
      for (double x : spec.walls) {
        if (std::abs(c - x) < spec.wall_window_h * h[i]) keep[i] = 0;
      }
    }
  }
  return keep;
}

BinnedProfile bin_profile(std::span<const double> coordinate, std::span<const double> value,
                          double lo, double hi, std::size_t bins) {
  if (coordinate.size() != value.size()) {
    throw std::invalid_argument("bin_profile: coordinate and value sizes differ");
  }
  if (bins == 0 || !(hi > lo)) throw std::invalid_argument("bin_profile: need bins > 0, hi > lo");
  BinnedProfile p;
  p.centre.resize(bins);
  p.mean.assign(bins, 0.0);
  p.stddev.assign(bins, 0.0);
  p.count.assign(bins, 0);
  const double width = (hi - lo) / static_cast<double>(bins);
  std::vector<double> sum_sq(bins, 0.0);
  for (std::size_t i = 0; i < coordinate.size(); ++i) {
    const double c = coordinate[i];
    if (!(c >= lo && c < hi)) continue;
    const auto b = std::min(bins - 1, static_cast<std::size_t>((c - lo) / width));
    p.mean[b] += value[i];
    sum_sq[b] += value[i] * value[i];
    ++p.count[b];
  }
  for (std::size_t b = 0; b < bins; ++b) {
    p.centre[b] = lo + (static_cast<double>(b) + 0.5) * width;
    if (p.count[b] == 0) continue;
    const double k = static_cast<double>(p.count[b]);
    p.mean[b] /= k;
    p.stddev[b] = std::sqrt(std::max(0.0, sum_sq[b] / k - p.mean[b] * p.mean[b]));
  }
  return p;
}

}  // namespace shockbench::verification
