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
std::pair<double, double> wilsonInterval(long long successes, long long trials,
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
