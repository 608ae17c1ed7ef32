#pragma once
// Shared helpers of the flow metrics (flow_metrics.hpp): binned density along a horizontal band
// and the first rise through a threshold.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::verification::fronts {

struct Band {
  std::vector<double> centre, mean;
  std::vector<std::size_t> count;
};

// Mean of `field` of the particles with y in [y_lo, y_hi), binned in x over [x_lo, x_hi).
inline Band band_profile(const solver::ParticleSet<2>& p, std::size_t n,
                         const std::vector<double>& field, double y_lo, double y_hi, double x_lo,
                         double x_hi, double width) {
  Band b;
  const auto bins = static_cast<std::size_t>(std::ceil((x_hi - x_lo) / width));
  b.centre.resize(bins);
  b.mean.assign(bins, 0.0);
  b.count.assign(bins, 0);
  for (std::size_t k = 0; k < bins; ++k) b.centre[k] = x_lo + (double(k) + 0.5) * width;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.x[i][0], y = p.x[i][1];
    if (y < y_lo || y >= y_hi || x < x_lo || x >= x_hi) continue;
    const auto k = static_cast<std::size_t>((x - x_lo) / width);
    if (k >= bins) continue;
    b.mean[k] += field[i];
    ++b.count[k];
  }
  for (std::size_t k = 0; k < bins; ++k) {
    if (b.count[k] > 0) b.mean[k] /= double(b.count[k]);
  }
  return b;
}

// x where the binned profile first rises through `threshold` from the left (interpolated
// between the centres of the last filled bin below and the first at or above); NaN if never.
inline double first_rise(const Band& b, double threshold) {
  std::size_t last = b.centre.size();
  for (std::size_t k = 0; k < b.centre.size(); ++k) {
    if (b.count[k] == 0) continue;
    if (b.mean[k] >= threshold) {
      if (last == b.centre.size()) return b.centre[k];
      const double f = (threshold - b.mean[last]) / (b.mean[k] - b.mean[last]);
      return b.centre[last] + f * (b.centre[k] - b.centre[last]);
    }
    last = k;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace shockbench::verification::fronts
