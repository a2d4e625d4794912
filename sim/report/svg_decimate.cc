#include "sim/report/svg_decimate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace uavsim::sim {
namespace {

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace

std::vector<std::size_t> decimateMinMax(const std::vector<double>& x, const std::vector<double>& y,
                                        std::size_t buckets) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("decimateMinMax: x has " + std::to_string(x.size()) +
                                " values and y " + std::to_string(y.size()) + "; give one y per x");
  }
  if (buckets < 1) throw std::invalid_argument("decimateMinMax: buckets must be at least 1");
  std::vector<std::size_t> keep;
  const std::size_t n = x.size();
  if (n <= 2 * buckets + 2) {
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(y[i])) keep.push_back(i);
    }
    return keep;
  }
  const double x0 = x.front(), span = x.back() - x.front();
  const auto add = [&](std::size_t i) {
    if (std::isfinite(y[i]) && (keep.empty() || keep.back() != i)) keep.push_back(i);
  };
  add(0);
  std::size_t i = 1;
  for (std::size_t b = 0; b < buckets && i < n - 1; ++b) {
    const double end = span > 0 ? x0 + span * static_cast<double>(b + 1) / buckets : x.back();
    std::size_t lo = n, hi = n;
    for (; i < n - 1 && (x[i] < end || b + 1 == buckets); ++i) {
      if (!std::isfinite(y[i])) continue;
      if (lo == n || y[i] < y[lo]) lo = i;
      if (hi == n || y[i] > y[hi]) hi = i;
    }
    if (lo == n) continue;
    add(std::min(lo, hi));
    add(std::max(lo, hi));
  }
  add(n - 1);
  return keep;
}

std::vector<std::size_t> simplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                          double tolerance) {
  if (!(tolerance >= 0)) {
    throw std::invalid_argument("simplifyPolyline: tolerance must be zero or positive");
  }
  const std::size_t n = points.size();
  if (n <= 2) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  std::vector<bool> kept(n, false);
  kept.front() = kept.back() = true;
  // An explicit stack: a 60 000-point flight must not recurse 60 000 deep.
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    double worst = -1;
    std::size_t worst_index = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = distanceToSegment(points[i], points[first], points[last]);
      if (d > worst) worst = d, worst_index = i;
    }
    if (worst > tolerance) {
      kept[worst_index] = true;
      stack.push_back({first, worst_index});
      stack.push_back({worst_index, last});
    }
  }
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; ++i) {
    if (kept[i]) keep.push_back(i);
  }
  return keep;
}

}  // namespace uavsim::sim
