#pragma once

#include <vector>

namespace uavsim::sim {

// A two-sided rank test's outcome.
struct RankTestResult {
  double statistic = 0.0;  // Mann-Whitney: U of the first sample; Wilcoxon: V (the sum
                           // of the ranks of the positive differences)
  double z = 0.0;          // the normal approximation's z (0 when exact)
  double p_value = 1.0;    // two-sided
  bool exact = false;      // p from the exact null distribution, not the approximation
  int n = 0;               // Mann-Whitney: both samples' sizes added; Wilcoxon: the
                           // non-zero differences
};

// The Wilcoxon-Mann-Whitney rank-sum test of two independent samples (location shift):
// with midranks R of x among x and y pooled, U = sum R(x) - n_x (n_x + 1) / 2, the
// number of pairs (x_i, y_j) with x_i > y_j (ties counting 1/2). Exact (the
// permutation distribution of the rank sum) when both samples have fewer than 50
// values and there are no ties; otherwise the normal approximation with the tie
// correction and a continuity correction of 1/2:
//   z = (U - n_x n_y / 2 -+ 1/2) / sqrt(n_x n_y / 12 ((N + 1) - sum(t^3 - t) / (N (N - 1)))),
// as R's wilcox.test(x, y). p = 1 when every value is the same. Throws
// std::invalid_argument for an empty sample or a non-finite value.
RankTestResult mannWhitneyU(const std::vector<double>& x, const std::vector<double>& y);

// The Wilcoxon signed-rank test of paired samples: the differences d = y - x, zeros
// dropped (Wilcoxon's convention), V = sum of the midranks of |d| over d > 0. Exact
// when fewer than 50 differences remain and no |d| ties; otherwise the normal
// approximation, z = (V - n (n + 1) / 4 -+ 1/2) / sqrt(n (n + 1) (2n + 1) / 24 -
// sum(t^3 - t) / 48), as R's wilcox.test(y, x, paired = TRUE). p = 1 when every
// difference is zero. Throws std::invalid_argument unless the samples have the same,
// non-zero size and finite values.
RankTestResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y);

// The standard normal's upper tail, P(Z > z) (Boost.Math).
double normalUpperTail(double z);

}  // namespace uavsim::sim
