#include "planning/fastest_smoothing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace uavsim::planning {
namespace {

BsplineTrajectoryOptions options() {
  BsplineTrajectoryOptions o;
  o.limits = {3.0, 2.0, 5.0};
  o.initial_yaw_rad = 0.0;
  return o;
}

const DistanceField& emptyField() {
  static const OccupancyGrid empty(GridGeometry(Eigen::Vector3d::Zero(), 1.0, {100, 100, 20}));
  static const DistanceField field(empty);
  return field;
}

// The longest time the reference spends below `speed_mps` away from its end, sampled every
// millisecond, turns in place (at rest, the yaw moving) aside.
double longestCrawl_s(const Trajectory& t, double speed_mps) {
  double longest = 0.0, stretch = 0.0;
  const Eigen::Vector3d end = t.sample(t.duration_s()).p_W;
  for (double s = 0.0; s < t.duration_s(); s += 1e-3) {
    const TrajectorySample x = t.sample(s);
    const bool turning = x.v_W.norm() == 0.0 && x.yaw_rate_radps != 0.0;
    const bool slow = x.v_W.norm() < speed_mps && !turning && (x.p_W - end).norm() > 0.5;
    stretch = slow ? stretch + 1e-3 : 0.0;
    longest = std::max(longest, stretch);
  }
  return longest;
}

// The path of a re-plan that starts inside the inflation of an obstacle sensed late: back and
// down 1.3 m to the nearest free cell, then forward again (a corner of 130 degrees).
const std::vector<Eigen::Vector3d> kBackOut{
    {37.35, 52.41, 8.48}, {36.5, 52.5, 7.5}, {40.5, 52.5, 7.5}, {48.5, 50.5, 8.5}, {90, 50, 8}};

TEST(FastestSmoothing, ACornerThatWouldBeCrawledBecomesAStopAndATurnInPlace) {
  const SmoothedPath curved = smoothPath(kBackOut, emptyField());
  const BsplineTrajectory crawled(curved.curve, options());
  ASSERT_EQ(curved.corner_turn_rad.size(), 3u);
  EXPECT_NEAR(curved.corner_turn_rad[0] * 180.0 / std::numbers::pi, 131.0, 1.0);
  // Flown as a curve at the one speed its tip allows, the corner is crawled.
  EXPECT_LT(crawled.curveSpeeds_mps().front(), 0.1);
  EXPECT_GT(longestCrawl_s(crawled, 0.15), 15.0);

  const FastestSmoothing fast = fastestSmoothing(kBackOut, emptyField(), options());
  EXPECT_EQ(fast.path.corner_distance_m[0], 0.0);  // a kink: the curve passes the corner
  EXPECT_GT(fast.path.corner_distance_m[1], 0.0);  // the milder corners stay rounded
  EXPECT_GT(fast.path.corner_distance_m[2], 0.0);
  EXPECT_LT(fast.reference.duration_s(), crawled.duration_s() - 15.0);
  EXPECT_LT(longestCrawl_s(fast.reference, 0.15), 1.0);
  // The stop is on the polyline, at the corner.
  double nearest = 1e9;
  for (double s = 0.0; s < fast.reference.duration_s(); s += 1e-2) {
    nearest = std::min(nearest, (fast.reference.sample(s).p_W - kBackOut[1]).norm());
  }
  EXPECT_LT(nearest, 1e-6);
}

// The same path from a stop facing forward (yaw 0.18): turning in place to back out, the yaw
// swings to about pi and back at the kink; flown off its heading, it never turns round.
TEST(FastestSmoothing, ABackOutIsFlownWithoutTurningRoundWhereThatIsFaster) {
  BsplineTrajectoryOptions o = options();
  o.initial_yaw_rad = 0.18;
  const FastestSmoothing turning = fastestSmoothing(kBackOut, emptyField(), o);
  const FastestSmoothing blended = fastestSmoothing(kBackOut, emptyField(), o, {}, true);
  const auto widestSwing = [](const Trajectory& t) {
    double widest = 0.0, previous = t.sample(0.0).yaw_rad, steepest = 0.0;
    for (double s = 1e-3; s < t.duration_s(); s += 1e-3) {
      const double yaw = t.sample(s).yaw_rad;
      widest = std::max(widest, std::abs(yaw - 0.18));
      steepest = std::max(steepest, std::abs(yaw - previous) / 1e-3);
      previous = yaw;
    }
    return std::pair{widest, steepest};
  };
  const auto [turned, turn_rate] = widestSwing(turning.reference);
  const auto [swung, blend_rate] = widestSwing(blended.reference);
  EXPECT_GT(turned, 2.5);  // facing back along the back-out
  EXPECT_LT(swung, 0.5);   // facing forward throughout
  EXPECT_LT(blended.reference.duration_s(), turning.reference.duration_s() - 4.0);
  // The yaw never steps, and turns within the yaw rate limit (1 rad/s).
  EXPECT_LE(turn_rate, 1.0 + 1e-6);
  EXPECT_LE(blend_rate, 1.0 + 1e-6);
  // Still the path: through the stop at the corner.
  double nearest = 1e9;
  for (double s = 0.0; s < blended.reference.duration_s(); s += 1e-2) {
    nearest = std::min(nearest, (blended.reference.sample(s).p_W - kBackOut[1]).norm());
  }
  EXPECT_LT(nearest, 1e-6);
}

TEST(FastestSmoothing, MildCornersStayTheSmoothersCurveExactly) {
  const std::vector<Eigen::Vector3d> poly{{5, 5, 5}, {30, 5, 5}, {50, 15, 5}, {80, 20, 8}};
  const SmoothedPath curved = smoothPath(poly, emptyField());
  const BsplineTrajectory reference(curved.curve, options());
  const FastestSmoothing fast = fastestSmoothing(poly, emptyField(), options());
  EXPECT_EQ(fast.path.corner_distance_m, curved.corner_distance_m);
  EXPECT_EQ(fast.path.curve.controlPoints(), curved.curve.controlPoints());
  EXPECT_EQ(fast.reference.duration_s(), reference.duration_s());
}

TEST(FastestSmoothing, AHairpinOfAReversalIsNeverSlowerThanItsCurve) {
  // Corners from 60 to 178 degrees: the result is the faster of curve and stop each time.
  for (double deg = 60.0; deg <= 178.0; deg += 8.0) {
    const double a = deg * std::numbers::pi / 180.0;
    const std::vector<Eigen::Vector3d> poly{
        {10, 50, 5},
        {30, 50, 5},
        Eigen::Vector3d(30, 50, 5) + 20.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0)};
    const BsplineTrajectory curve(smoothPath(poly, emptyField()).curve, options());
    const FastestSmoothing fast = fastestSmoothing(poly, emptyField(), options());
    EXPECT_LE(fast.reference.duration_s(), curve.duration_s()) << deg << " degrees";
    if (deg >= 120.0) {
      EXPECT_EQ(fast.path.kinks, 1) << deg << " degrees";
    }
  }
}

}  // namespace
}  // namespace uavsim::planning
