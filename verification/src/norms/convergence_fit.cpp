#include <cmath>
#include <limits>
#include <stdexcept>

#include <gsl/gsl_cdf.h>

#include <shockbench/verification/norms/convergence_fit.hpp>

namespace shockbench::verification {
namespace {

void check_positive(std::span<const double> xs, const char* what) {
  for (double x : xs) {
    if (!(std::isfinite(x) && x > 0)) {
      throw std::invalid_argument(std::string("convergence fit: every ") + what
                                  + " must be finite and > 0");
    }
  }
}

}  // namespace

ConvergenceFit fit_convergence(std::span<const double> h, std::span<const double> error) {
  const std::size_t n = h.size();
  if (n < 2 || error.size() != n) {
    throw std::invalid_argument("convergence fit: needs >= 2 (h, error) pairs of equal length");
  }
  check_positive(h, "h");
  check_positive(error, "error");
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += std::log(h[k]);
    my += std::log(error[k]);
  }
  mx /= double(n);
  my /= double(n);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = std::log(h[k]) - mx, dy = std::log(error[k]) - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0)) throw std::invalid_argument("convergence fit: the h values must differ");
  ConvergenceFit fit;
  fit.order = sxy / sxx;
  fit.log_constant = my - fit.order * mx;
  const double residual = std::max(0.0, syy - fit.order * sxy);
  fit.r_squared = syy > 0 ? 1.0 - residual / syy : 1.0;
  if (n > 2) {
    fit.standard_error = std::sqrt(residual / double(n - 2) / sxx);
    const double t = gsl_cdf_tdist_Pinv(0.975, double(n - 2));
    fit.ci95_low = fit.order - t * fit.standard_error;
    fit.ci95_high = fit.order + t * fit.standard_error;
  } else {
    // Two points determine the line exactly: no estimate of its uncertainty.
    fit.standard_error = std::numeric_limits<double>::infinity();
    fit.ci95_low = -std::numeric_limits<double>::infinity();
    fit.ci95_high = std::numeric_limits<double>::infinity();
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    fit.pair_rates.push_back(std::log(error[k] / error[k + 1]) / std::log(h[k] / h[k + 1]));
  }
  return fit;
}

std::vector<double> self_convergence_rates(std::span<const double> h,
                                           std::span<const double> differences) {
  if (differences.size() + 1 != h.size() || differences.size() < 2) {
    throw std::invalid_argument(
        "self-convergence: needs >= 3 resolutions and one difference per successive pair");
  }
  check_positive(h, "h");
  check_positive(differences, "difference");
  std::vector<double> rates;
  for (std::size_t k = 0; k + 1 < differences.size(); ++k) {
    rates.push_back(std::log(differences[k] / differences[k + 1]) / std::log(h[k] / h[k + 1]));
  }
  return rates;
}

}  // namespace shockbench::verification
