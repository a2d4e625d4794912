#include "planning/bspline.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::planning {
namespace {

// Cox-de Boor recursion on the integer knots 0, 1, 2, ...: N_{i,1} is the indicator of
// [i, i+1), N_{i,k}(x) = (x - i) / (k - 1) N_{i,k-1}(x) + (i + k - x) / (k - 1) N_{i+1,k-1}(x).
double coxDeBoor(int i, int k, double x) {
  if (k == 1) return (x >= i && x < i + 1) ? 1.0 : 0.0;
  return (x - i) / (k - 1) * coxDeBoor(i, k - 1, x) +
         (i + k - x) / (k - 1) * coxDeBoor(i + 1, k - 1, x);
}

TEST(UniformCubicBasis, SumsToOneAndEqualsCoxDeBoorOnUniformKnots) {
  for (int step = 0; step < 100; ++step) {
    const double u = step / 100.0;
    const auto n = uniformCubicBasis(u);
    EXPECT_NEAR(n[0] + n[1] + n[2] + n[3], 1.0, 1e-15) << u;
    // On the span [3, 4) of the knots 0..7 the four cubics (order 4) that are nonzero are
    // N_0..N_3, in this order.
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(n[i], coxDeBoor(i, 4, 3.0 + u), 1e-14) << i << " " << u;
    // The paper's closed forms.
    EXPECT_NEAR(n[0], std::pow(1 - u, 3) / 6, 1e-15);
    EXPECT_NEAR(n[1], (3 * u * u * u - 6 * u * u + 4) / 6, 1e-15);
    EXPECT_NEAR(n[2], (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, 1e-15);
    EXPECT_NEAR(n[3], u * u * u / 6, 1e-15);
    // Derivatives of a partition of unity sum to zero.
    for (int d = 1; d <= 3; ++d) {
      const auto nd = uniformCubicBasis(u, d);
      EXPECT_NEAR(nd[0] + nd[1] + nd[2] + nd[3], 0.0, 1e-14);
    }
  }
  EXPECT_THROW(uniformCubicBasis(0.5, 4), std::invalid_argument);
}

TEST(UniformCubicBasis, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (const double u : {0.1, 0.37, 0.5, 0.9}) {
    for (int d = 1; d <= 3; ++d) {
      const auto lo = uniformCubicBasis(u - h, d - 1), hi = uniformCubicBasis(u + h, d - 1);
      const auto nd = uniformCubicBasis(u, d);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(nd[i], (hi[i] - lo[i]) / (2 * h), 1e-6);
    }
  }
}

TEST(UniformCubicBspline, IsC2AcrossEveryKnot) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> coord(-10, 10);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 9; ++i) points.emplace_back(coord(rng), coord(rng), coord(rng));
  const UniformCubicBspline c(points);
  ASSERT_EQ(c.spanCount(), 6);
  for (int k = 0; k + 1 < c.spanCount(); ++k) {
    for (int d = 0; d <= 2; ++d) {
      EXPECT_LT((c.evaluateSpan(k, 1.0, d) - c.evaluateSpan(k + 1, 0.0, d)).norm(), 1e-12)
          << "knot " << k + 1 << " derivative " << d;
    }
  }
  // The third derivative is piecewise constant and jumps at a knot in general.
  EXPECT_GT((c.evaluateSpan(2, 1.0, 3) - c.evaluateSpan(3, 0.0, 3)).norm(), 1e-6);
}

TEST(UniformCubicBspline, ClampedStartsAndEndsExactlyOnItsEndsAtRest) {
  const std::vector<Eigen::Vector3d> points{{1, 2, 3}, {5, -1, 3}, {7, 4, 9}, {-2, 0.5, 4}};
  const UniformCubicBspline c = UniformCubicBspline::clamped(points);
  EXPECT_EQ(c.controlPoints().size(), points.size() + 4);
  EXPECT_EQ(c.evaluate(0.0), points.front());
  EXPECT_EQ(c.evaluate(c.spanCount()), points.back());
  for (int d = 1; d <= 2; ++d) {
    EXPECT_EQ(c.evaluate(0.0, d), Eigen::Vector3d::Zero());
    EXPECT_LT(c.evaluate(c.spanCount(), d).norm(), 1e-14);
  }
  // Out-of-range parameters clamp.
  EXPECT_EQ(c.evaluate(-1.0), points.front());
  EXPECT_EQ(c.evaluate(100.0), points.back());
  // One point: a curve that stays on it.
  const UniformCubicBspline one = UniformCubicBspline::clamped({{4, 5, 6}});
  EXPECT_EQ(one.evaluate(0.7), Eigen::Vector3d(4, 5, 6));
}

TEST(UniformCubicBspline, RejectsTooFewOrNonFinitePoints) {
  EXPECT_THROW(UniformCubicBspline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(UniformCubicBspline::clamped({}), std::invalid_argument);
  EXPECT_THROW(UniformCubicBspline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {NAN, 0, 0}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::planning
