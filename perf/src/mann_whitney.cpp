#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <shockbench/perf/mann_whitney.hpp>

namespace shockbench::perf {
namespace {

constexpr std::size_t exact_auto_limit = 10;  // per sample, for the automatic method
constexpr std::size_t exact_max_total = 60;   // C(60, 30) ~ 1.2e17: counts still exact in double

struct Ranked {
  double rank_sum_x = 0.0;
  double tie_term = 0.0;  // sum over groups of equal values of t^3 - t
  bool ties = false;
};

// Mid-ranks (1-based) of the pooled sample; returns the rank sum of the first n1 entries.
Ranked rank_pooled(std::span<const double> x, std::span<const double> y) {
  struct Entry {
    double value;
    bool from_x;
  };
  std::vector<Entry> pooled;
  pooled.reserve(x.size() + y.size());
  for (double v : x) pooled.push_back({v, true});
  for (double v : y) pooled.push_back({v, false});
  std::sort(pooled.begin(), pooled.end(),
            [](const Entry& a, const Entry& b) { return a.value < b.value; });
  Ranked r;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j].value == pooled[i].value) ++j;
    const double t = static_cast<double>(j - i);
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) {
      if (pooled[k].from_x) r.rank_sum_x += mid_rank;
    }
    if (j - i > 1) {
      r.ties = true;
      r.tie_term += t * t * t - t;
    }
    i = j;
  }
  return r;
}

// counts[u] = number of orderings of n1 x's and n2 y's (out of C(n1 + n2, n1)) in which U of x
// equals u. Recurrence of Mann & Whitney (1947): the largest element is either an x, which then
// exceeds all n2 y's, or a y, which exceeds nothing: c(i, j, u) = c(i-1, j, u-j) + c(i, j-1, u).
std::vector<double> u_counts(std::size_t n1, std::size_t n2) {
  // row[j] holds c(i, j, .) for the current i, as a vector of length i*j + 1.
  std::vector<std::vector<double>> row(n2 + 1);
  for (std::size_t j = 0; j <= n2; ++j) row[j] = {1.0};  // i = 0: U = 0 in one way
  for (std::size_t i = 1; i <= n1; ++i) {
    std::vector<std::vector<double>> next(n2 + 1);
    next[0] = {1.0};  // j = 0: U = 0 in one way
    for (std::size_t j = 1; j <= n2; ++j) {
      std::vector<double> c(i * j + 1, 0.0);
      const auto& from_x = row[j];       // c(i-1, j, .), shifted by j
      const auto& from_y = next[j - 1];  // c(i, j-1, .)
      for (std::size_t u = 0; u < from_x.size(); ++u) c[u + j] += from_x[u];
      for (std::size_t u = 0; u < from_y.size(); ++u) c[u] += from_y[u];
      next[j] = std::move(c);
    }
    row = std::move(next);
  }
  return row[n2];
}

double exact_two_sided(double u_max, std::size_t n1, std::size_t n2) {
  const auto counts = u_counts(n1, n2);
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  const auto from = static_cast<std::size_t>(std::llround(u_max));
  double tail = 0.0;
  for (std::size_t u = from; u < counts.size(); ++u) tail += counts[u];
  return std::min(1.0, 2.0 * tail / total);
}

void check_sample(std::span<const double> s, const char* name) {
  if (s.empty())
    throw std::invalid_argument(std::string("mann_whitney_u: sample ") + name + " is empty");
  for (double v : s) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string("mann_whitney_u: sample ") + name
                                  + " has a non-finite value");
    }
  }
}

}  // namespace

MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                                 MannWhitneyMethod method, bool continuity) {
  check_sample(x, "x");
  check_sample(y, "y");
  const std::size_t n1 = x.size(), n2 = y.size();
  const double d1 = static_cast<double>(n1), d2 = static_cast<double>(n2);
  const Ranked ranked = rank_pooled(x, y);

  MannWhitneyResult r;
  r.ties = ranked.ties;
  r.u1 = ranked.rank_sum_x - d1 * (d1 + 1.0) / 2.0;
  r.u2 = d1 * d2 - r.u1;

  if (method == MannWhitneyMethod::automatic) {
    method = (!ranked.ties && n1 <= exact_auto_limit && n2 <= exact_auto_limit)
                 ? MannWhitneyMethod::exact
                 : MannWhitneyMethod::asymptotic;
  }
  if (method == MannWhitneyMethod::exact) {
    if (ranked.ties) {
      throw std::invalid_argument("mann_whitney_u: method exact needs samples without ties");
    }
    if (n1 + n2 > exact_max_total) {
      throw std::invalid_argument("mann_whitney_u: method exact allows n1 + n2 <= 60, got "
                                  + std::to_string(n1 + n2));
    }
    r.exact = true;
    r.p_value = exact_two_sided(std::max(r.u1, r.u2), n1, n2);
    return r;
  }

  const double n = d1 + d2;
  const double mean = d1 * d2 / 2.0;
  const double variance = d1 * d2 / 12.0 * ((n + 1.0) - ranked.tie_term / (n * (n - 1.0)));
  if (!(variance > 0.0)) {  // every value equal: no evidence of a difference
    r.p_value = 1.0;
    return r;
  }
  const double sd = std::sqrt(variance);
  const double distance = r.u1 - mean;
  const double correction = continuity ? 0.5 : 0.0;
  // U is a multiple of 1/2, so |distance| is 0 or >= 1/2: the correction never crosses the mean.
  const double shrunk = distance > 0   ? distance - correction
                        : distance < 0 ? distance + correction
                                       : 0.0;
  r.z = shrunk / sd;
  r.p_value = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));  // 2 Q(|z|)
  return r;
}

double mann_whitney_smallest_p(std::size_t n1, std::size_t n2) {
  if (n1 == 0 || n2 == 0) return 1.0;
  // C(n1 + n2, n1) as a product, in double (only its size matters here).
  double binomial = 1.0;
  const std::size_t k = std::min(n1, n2);
  for (std::size_t i = 1; i <= k; ++i) {
    binomial *= static_cast<double>(n1 + n2 - k + i) / static_cast<double>(i);
  }
  return std::min(1.0, 2.0 / binomial);
}

}  // namespace shockbench::perf
