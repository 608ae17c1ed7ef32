#pragma once
// Error norms of a particle field against the exact solution sampled at the particle positions.
//
// With errors e_i = q_i - q_exact(x_i) over the particles i that the mask keeps, and weights w_i,
//   L1   = sum_i w_i |e_i| / sum_i w_i
//   L2   = sqrt( sum_i w_i e_i^2 / sum_i w_i )
//   Linf = max_i |e_i|
// Two weightings, always named in the output: the plain particle mean (w_i = 1) and the volume
// weighting w_i = m_i / rho_i, which approximates the integral norm (1/V) int |e| dV of grid codes.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <shockbench/verification/norms/exact_solution.hpp>

namespace shockbench::verification {

enum class Weighting { particle, volume };
std::string_view to_string(Weighting w);  // "particle", "volume"

struct NormValues {
  double L1 = 0.0;
  double L2 = 0.0;
  double Linf = 0.0;
  std::size_t n = 0;  // particles (or bins) that entered the norm
};

// `weight` and `keep` may be empty (all ones, all kept); otherwise they have value.size() entries.
// Throws std::invalid_argument when sizes differ or nothing is kept.
NormValues error_norms(std::span<const double> value, std::span<const double> exact,
                       std::span<const double> weight = {},
                       std::span<const std::uint8_t> keep = {});

// Volume weights m_i / rho_i.
std::vector<double> volume_weights(std::span<const double> mass, std::span<const double> density);

// Where norms are not taken: a window of half-width k*h_i around each jump of the reference
// solution, and within k*h_i of the origin or of a wall (wall heating in Noh, wall layers).
struct MaskSpec {
  double jump_window_h = 0.0;    // k for the jumps (0: no jump window)
  double origin_window_h = 0.0;  // k for the origin (0: none); coordinate is |x| or r
  std::vector<double> walls;     // wall positions in the same coordinate
  double wall_window_h = 0.0;    // k for the walls
  bool empty() const { return jump_window_h == 0 && origin_window_h == 0 && wall_window_h == 0; }
};

// Which norms a case reports: the profile coordinate, the bins of binned profiles, the window of
// the coordinate the norms cover, and the mask around jumps and the origin.
struct MetricsSpec {
  ProfileCoordinate profile = ProfileCoordinate::x;
  std::size_t bins = 100;
  double window_lo = -1e300, window_hi = 1e300;  // norms only inside [lo, hi] of the coordinate
  MaskSpec mask;
};

// One flag per particle: 1 = kept. `coordinate` is x (planar) or r (radial) of each particle.
std::vector<std::uint8_t> build_mask(std::span<const double> coordinate, std::span<const double> h,
                                     std::span<const double> jumps, const MaskSpec& spec);

// A profile binned in the coordinate, as grid-code users compare: `bins` equal bins on [lo, hi),
// the mean of the field over the particles of each bin. Empty bins are marked by count 0.
struct BinnedProfile {
  std::vector<double> centre;
  std::vector<double> mean;
  std::vector<double> stddev;
  std::vector<std::size_t> count;
};
BinnedProfile bin_profile(std::span<const double> coordinate, std::span<const double> value,
                          double lo, double hi, std::size_t bins);

}  // namespace shockbench::verification
