#include "sim/report/svg_histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/report/svg_scale.h"

namespace uavsim::sim {

Histogram histogram(const std::vector<double>& values, int approx_bins) {
  if (approx_bins < 1) throw std::invalid_argument("histogram: approx_bins must be at least 1");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  Histogram h;
  if (!(lo <= hi)) return h;
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
    const double half = std::max(0.5, 0.1 * std::fabs(lo));
    lo -= half, hi += half;
  }
  const double step = niceStep(lo, hi, approx_bins);
  const double first = std::floor(lo / step + 1e-9) * step;
  int bins = std::max(1, static_cast<int>(std::ceil((hi - first) / step - 1e-9)));
  for (int i = 0; i <= bins; ++i) h.edges.push_back(first + i * step);
  h.counts.assign(bins, 0.0);
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    const int bin =
        std::clamp(static_cast<int>(std::floor((v - first) / step + 1e-9)), 0, bins - 1);
    h.counts[bin] += 1;
  }
  return h;
}

}  // namespace uavsim::sim
