#include "sim/report/monte_carlo_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavsim::sim {

std::pair<double, double> wilsonInterval(long long successes, long long trials, double z) {
  if (trials <= 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("wilsonInterval: need 0 <= successes <= trials and trials > 0");
  }
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At p = 0 (p = 1) the lower (upper) bound is exactly 0 (1): centre -+ half cancel
  // there, and rounding must neither leave 0.9999999999999998 nor push past.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

std::pair<double, double> newcombeDifferenceInterval(long long successes_1, long long trials_1,
                                                     long long successes_2, long long trials_2,
                                                     double z) {
  const auto [l1, u1] = wilsonInterval(successes_1, trials_1, z);
  const auto [l2, u2] = wilsonInterval(successes_2, trials_2, z);
  const double p1 = static_cast<double>(successes_1) / static_cast<double>(trials_1);
  const double p2 = static_cast<double>(successes_2) / static_cast<double>(trials_2);
  const double below = std::sqrt((p1 - l1) * (p1 - l1) + (u2 - p2) * (u2 - p2));
  const double above = std::sqrt((u1 - p1) * (u1 - p1) + (p2 - l2) * (p2 - l2));
  return {std::max(-1.0, p1 - p2 - below), std::min(1.0, p1 - p2 + above)};
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw std::invalid_argument("percentile of an empty sample");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("percentile: q must be in [0, 1]");
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

MetricStats metricStats(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("metricStats of an empty sample");
  std::sort(values.begin(), values.end());
  MetricStats s;
  s.count = static_cast<long long>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  if (s.count > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(squares / static_cast<double>(s.count - 1));
  }
  s.min = values.front();
  s.max = values.back();
  s.p50 = percentile(values, 0.5);
  s.p95 = percentile(values, 0.95);
  return s;
}

}  // namespace uavsim::sim
