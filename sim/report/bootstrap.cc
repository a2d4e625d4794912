#include "sim/report/bootstrap.h"

#include <algorithm>
#include <stdexcept>

#include "sim/base/random_streams.h"
#include "sim/report/monte_carlo_stats.h"

namespace uavsim::sim {
namespace {

// Uniform indices in [0, n) from SplitMix64 in counter mode (53-bit doubles), so a
// bootstrap reads the same on every standard library.
class IndexDraws {
 public:
  explicit IndexDraws(std::uint64_t seed) : state_(seed) {}
  std::size_t operator()(std::size_t n) {
    state_ += 0x9e3779b97f4a7c15ULL;
    const double u = static_cast<double>(splitmix64(state_) >> 11) * 0x1.0p-53;
    return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
  }

 private:
  std::uint64_t state_;
};

// The median, reordering `v` (not empty): nth_element is linear where a sort is not.
double medianInPlace(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double below = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return below + 0.5 * (v[mid] - below);
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("median of an empty sample");
  return medianInPlace(values);
}

BootstrapInterval bootstrapMedianDifference(const std::vector<double>& x,
                                            const std::vector<double>& y, bool paired,
                                            int resamples, std::uint64_t seed) {
  if (x.empty() || y.empty()) throw std::invalid_argument("bootstrap: a sample is empty");
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be at least 1");
  if (paired && x.size() != y.size()) {
    throw std::invalid_argument("bootstrap: paired samples must have the same size");
  }
  IndexDraws draw(seed);
  std::vector<double> xs(x.size()), ys(y.size()), differences;
  differences.reserve(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    if (paired) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        const std::size_t k = draw(x.size());
        xs[i] = x[k];
        ys[i] = y[k];
      }
    } else {
      for (double& v : xs) v = x[draw(x.size())];
      for (double& v : ys) v = y[draw(y.size())];
    }
    differences.push_back(medianInPlace(ys) - medianInPlace(xs));
  }
  std::sort(differences.begin(), differences.end());
  return {percentile(differences, 0.025), percentile(differences, 0.975)};
}

}  // namespace uavsim::sim
