#pragma once
// Convergence order from a resolution ladder: the least-squares line through
// (log h_k, log E_k), where h is the mean particle spacing and E an error norm, so the slope is
// the observed order (E ~ C h^p). Reported with its standard error, a 95% confidence interval
// (Student t with n - 2 degrees of freedom), R^2, and the rate between each consecutive pair,
// p_k = log(E_k / E_{k+1}) / log(h_k / h_{k+1}).

#include <span>
#include <vector>

namespace shockbench::verification {

struct ConvergenceFit {
  double order = 0.0;           // fitted slope p
  double log_constant = 0.0;    // intercept: log E = log_constant + p log h
  double standard_error = 0.0;  // of the slope; +inf with two points
  double ci95_low = 0.0, ci95_high = 0.0;
  double r_squared = 0.0;
  std::vector<double> pair_rates;  // one per consecutive pair, in input order
};

// h and error must have the same length >= 2, all entries finite and > 0, h distinct.
// Throws std::invalid_argument otherwise.
ConvergenceFit fit_convergence(std::span<const double> h, std::span<const double> error);

// Self-convergence where no exact solution exists: from differences D_k = ||q_k - q_{k+1}||
// between successive resolutions h_k (coarse to fine, constant or varying ratio), the rate
// between consecutive differences, p_k = log(D_k / D_{k+1}) / log(h_k / h_{k+1}).
std::vector<double> self_convergence_rates(std::span<const double> h,
                                           std::span<const double> differences);

}  // namespace shockbench::verification
