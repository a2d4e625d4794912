#pragma once

#include <utility>
#include <vector>

namespace uavsim::sim {

// The Wilson score interval of a binomial proportion: `successes` of `trials`, at the
// two-sided level of z (1.959963984540054 for 95%):
//   centre = (p + z^2/2n) / (1 + z^2/n),
//   half   = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2),   p = successes / n.
// Unlike p +- z sqrt(p(1-p)/n) it stays inside [0, 1] and is not empty at p = 0 or 1.
// Throws std::invalid_argument unless 0 <= successes <= trials and trials > 0.
// At successes == trials the upper bound is exactly 1, at 0 the lower exactly 0.
std::pair<double, double> wilsonInterval(long long successes, long long trials,
                                         double z = 1.959963984540054);

// The interval of the difference of two independent proportions p1 - p2 (p_i =
// successes_i / trials_i) by Newcombe's hybrid score method (method 10 of Newcombe,
// "Interval estimation for the difference between independent proportions: comparison
// of eleven methods", Statistics in Medicine 17 (1998) 873-890), from the Wilson
// intervals (l_i, u_i) of each:
//   [p1 - p2 - sqrt((p1 - l1)^2 + (u2 - p2)^2),  p1 - p2 + sqrt((u1 - p1)^2 + (p2 - l2)^2)].
// Inside [-1, 1], not empty at 0 or 1. Throws std::invalid_argument as wilsonInterval.
std::pair<double, double> newcombeDifferenceInterval(long long successes_1, long long trials_1,
                                                     long long successes_2, long long trials_2,
                                                     double z = 1.959963984540054);

// The q-quantile (q in [0, 1]) of `sorted` (ascending, not empty) by linear
// interpolation between order statistics, numpy's default ("linear", Hyndman and Fan
// type 7): with h = (n - 1) q, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
// Throws std::invalid_argument for an empty sample or q outside [0, 1].
double percentile(const std::vector<double>& sorted, double q);

// The statistics of one metric of a batch over the runs that report it.
struct MetricStats {
  long long count = 0;
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1 in the denominator); 0 for n = 1
  double min = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

// Throws std::invalid_argument for an empty sample.
MetricStats metricStats(std::vector<double> values);

}  // namespace uavsim::sim
