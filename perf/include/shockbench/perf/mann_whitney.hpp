#pragma once
// Two-sided Mann–Whitney U test (Mann & Whitney 1947), the test Google Benchmark's compare.py
// runs over the repetitions of two benchmark runs: is a value of one sample as likely to exceed a
// value of the other as the reverse?
//
// U1 = R1 - n1 (n1 + 1) / 2, with R1 the sum of the (mid-)ranks of x in the pooled sample, is the
// number of pairs (x_i, y_j) with x_i > y_j, ties counting 1/2; U2 = n1 n2 - U1.
// - exact: the null distribution of U by the recurrence of Mann & Whitney (1947), valid without
//   ties; p = min(1, 2 P(U >= max(U1, U2))).
// - asymptotic: the normal approximation with mean n1 n2 / 2, the tie-corrected variance
//   n1 n2 / 12 [(n + 1) - sum(t^3 - t) / (n (n - 1))] (t: sizes of the groups of equal values)
//   and a continuity correction of 1/2 towards the mean; p = min(1, 2 Q(|z|)).
// - automatic: exact when there are no ties and n1, n2 <= 10; asymptotic otherwise.
// These are the definitions of scipy.stats.mannwhitneyu (two-sided, use_continuity=True).

#include <cstddef>
#include <span>

namespace shockbench::perf {

enum class MannWhitneyMethod { automatic, exact, asymptotic };

struct MannWhitneyResult {
  double u1 = 0.0;       // statistic of the first sample x
  double u2 = 0.0;       // n1 n2 - u1
  double p_value = 1.0;  // two-sided
  double z = 0.0;        // normal deviate of u1 (asymptotic method only; 0 for exact)
  bool exact = false;    // which method produced p_value
  bool ties = false;     // whether the pooled sample has equal values
};

// Throws std::invalid_argument for an empty sample, a non-finite value, or method exact with ties
// or with n1 + n2 > 60 (where the counts of the recurrence lose precision in double).
MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                                 MannWhitneyMethod method = MannWhitneyMethod::automatic,
                                 bool continuity = true);

// The smallest two-sided p-value the exact test can reach with samples of these sizes,
// 2 / C(n1 + n2, n1) (complete separation): with fewer repetitions than it takes for this to fall
// below alpha, no difference can be called significant.
double mann_whitney_smallest_p(std::size_t n1, std::size_t n2);

}  // namespace shockbench::perf
