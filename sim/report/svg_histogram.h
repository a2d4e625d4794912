#pragma once

#include <vector>

namespace uavsim::sim {

// Counts of values in bins of equal width; counts[i] is the number of values in
// [edges[i], edges[i + 1]) (the last bin also holds its upper edge). The bins are about
// `approx_bins` "nice" steps (1, 2 or 5 times a power of ten) from a whole step at or
// below the smallest value to one at or above the largest. Non-finite values are not
// counted; no finite value gives no bins. Throws std::invalid_argument for
// approx_bins < 1.
struct Histogram {
  std::vector<double> edges;
  std::vector<double> counts;
};

Histogram histogram(const std::vector<double>& values, int approx_bins);

}  // namespace uavsim::sim
