#pragma once

#include <cstdint>
#include <vector>

namespace uavsim::sim {

struct BootstrapInterval {
  double lo = 0.0;
  double hi = 0.0;
};

// The 95 % percentile bootstrap interval of median(y) - median(x): `resamples` times,
// draw each sample anew with replacement (x and y apart; or, when `paired`, the same
// indices for both, so that pairs stay together), take the difference of the medians
// (type 7, as percentile()), and return its 2.5 and 97.5 percentiles. Deterministic:
// the draws come from SplitMix64 seeded with `seed`, the same on every platform.
// Throws std::invalid_argument for an empty sample, resamples < 1, or paired samples
// of different sizes.
BootstrapInterval bootstrapMedianDifference(const std::vector<double>& x,
                                            const std::vector<double>& y, bool paired,
                                            int resamples, std::uint64_t seed);

// The median of `values` (not empty): the mean of the two middle values of an even count.
double median(std::vector<double> values);

}  // namespace uavsim::sim
