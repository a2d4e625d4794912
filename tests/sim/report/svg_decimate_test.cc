#include "sim/report/svg_decimate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace uavsim::sim {
namespace {

TEST(DecimateMinMax, KeepsTheExtremesOfALongSeries) {
  // A 10-minute log at 100 Hz with one positive and one negative spike.
  const std::size_t n = 60000;
  std::vector<double> t(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 0.01 * i;
    y[i] = std::sin(0.05 * t[i]);
  }
  y[31234] = 50.0;
  y[777] = -20.0;
  const std::size_t buckets = 1000;
  const std::vector<std::size_t> keep = decimateMinMax(t, y, buckets);
  EXPECT_LE(keep.size(), 2 * buckets + 2);
  EXPECT_GE(keep.size(), buckets);  // every bucket has a min and a max
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), n - 1);
  EXPECT_TRUE(std::adjacent_find(keep.begin(), keep.end(), std::greater_equal<>()) == keep.end());
  EXPECT_NE(std::find(keep.begin(), keep.end(), 31234u), keep.end());
  EXPECT_NE(std::find(keep.begin(), keep.end(), 777u), keep.end());
  // The decimated series spans the same range as the original.
  double lo = 1e9, hi = -1e9;
  for (std::size_t i : keep) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
  EXPECT_EQ(lo, -20.0);
  EXPECT_EQ(hi, 50.0);
}

TEST(DecimateMinMax, KeepsAShortSeriesWholeAndSkipsNonFiniteValues) {
  const std::vector<double> t{0, 1, 2, 3}, y{1, NAN, 3, 4};
  EXPECT_EQ(decimateMinMax(t, y, 10), (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_THROW(decimateMinMax({0, 1}, {0}, 10), std::invalid_argument);
  EXPECT_THROW(decimateMinMax(t, y, 0), std::invalid_argument);
}

TEST(SimplifyPolyline, DropsCollinearPointsAndKeepsCorners) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i <= 10; ++i) p.emplace_back(i, 0);
  for (int j = 1; j <= 10; ++j) p.emplace_back(10, j);
  EXPECT_EQ(simplifyPolyline(p, 1e-6), (std::vector<std::size_t>{0, 10, 20}));
  EXPECT_THROW(simplifyPolyline(p, -1), std::invalid_argument);
}

TEST(SimplifyPolyline, NoDroppedPointIsFartherThanTheTolerance) {
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 1.0);
  std::vector<Eigen::Vector2d> p{Eigen::Vector2d::Zero()};
  for (int i = 0; i < 3000; ++i) p.push_back(p.back() + Eigen::Vector2d(step(rng), step(rng)));
  const double tolerance = 2.0;
  const std::vector<std::size_t> keep = simplifyPolyline(p, tolerance);
  EXPECT_LT(keep.size(), p.size() / 2);
  // Each dropped point is within the tolerance of the kept segment that spans it.
  for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
    const Eigen::Vector2d a = p[keep[k]], b = p[keep[k + 1]];
    for (std::size_t i = keep[k] + 1; i < keep[k + 1]; ++i) {
      const double s = std::clamp((p[i] - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      EXPECT_LE((p[i] - (a + s * (b - a))).norm(), tolerance + 1e-12) << "point " << i;
    }
  }
}

}  // namespace
}  // namespace uavsim::sim
