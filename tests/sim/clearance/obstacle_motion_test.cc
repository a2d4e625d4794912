#include "sim/clearance/obstacle_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uavsim::sim {
namespace {

// An L: 3 m along +x, then 4 m along +y; 7 m in all, 5 m back to the start.
DynamicObstacle lShape(double speed_mps, double start_s, bool loop) {
  DynamicObstacle o;
  o.name = "bird";
  o.waypoints_W = {{1, 2, 5}, {4, 2, 5}, {4, 6, 5}};
  o.speed_mps = speed_mps;
  o.start_s = start_s;
  o.loop = loop;
  return o;
}

DynamicObstacle walk(double speed_mps) {
  DynamicObstacle o;
  o.name = "car";
  o.motion = DynamicObstacle::Motion::kRandomWalk;
  o.waypoints_W = {{0, 0, 0.5}};
  o.walk_region.min_W = {-10, -5, 0.5};
  o.walk_region.max_W = {10, 5, 1.5};
  o.speed_mps = speed_mps;
  return o;
}

TEST(ObstacleMotion, PositionsAtKnownTimesAlongThePolyline) {
  const ObstacleMotion m(lShape(2.0, 0.0, false), 60.0, 1);
  EXPECT_DOUBLE_EQ(m.length_m(), 7.0);
  // 2 m/s: the corner at 1.5 s, the end at 3.5 s.
  EXPECT_NEAR((m.p_W(0.0) - Eigen::Vector3d(1, 2, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.p_W(0.5) - Eigen::Vector3d(2, 2, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.p_W(1.5) - Eigen::Vector3d(4, 2, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.p_W(2.5) - Eigen::Vector3d(4, 4, 5)).norm(), 0.0, 1e-12);
  // Queried out of order: still a function of time.
  EXPECT_NEAR((m.p_W(0.5) - Eigen::Vector3d(2, 2, 5)).norm(), 0.0, 1e-12);
}

TEST(ObstacleMotion, DistanceAlongThePathIsSpeedTimesTime) {
  const ObstacleMotion m(lShape(1.3, 0.0, false), 60.0, 1);
  for (double t = 0.0; t < 7.0 / 1.3; t += 0.071) {
    const double s = 1.3 * t;  // arc length
    const Eigen::Vector3d expected =
        s <= 3.0 ? Eigen::Vector3d(1 + s, 2, 5) : Eigen::Vector3d(4, 2 + (s - 3.0), 5);
    EXPECT_NEAR((m.p_W(t) - expected).norm(), 0.0, 1e-12) << "t = " << t;
  }
}

TEST(ObstacleMotion, WaitsAtTheFirstWaypointUntilStart) {
  const ObstacleMotion m(lShape(2.0, 3.0, false), 60.0, 1);
  for (double t : {0.0, 1.0, 2.999}) {
    EXPECT_EQ(m.p_W(t), Eigen::Vector3d(1, 2, 5));
    EXPECT_EQ(m.v_W(t), Eigen::Vector3d::Zero());
    EXPECT_EQ(m.yaw_rad(t), 0.0);
  }
  EXPECT_NEAR((m.p_W(3.5) - Eigen::Vector3d(2, 2, 5)).norm(), 0.0, 1e-12);
}

TEST(ObstacleMotion, StopsAtTheLastWaypointKeepingItsHeading) {
  const ObstacleMotion m(lShape(2.0, 1.0, false), 60.0, 1);
  for (double t : {4.5, 5.0, 100.0}) {  // the end at 1 + 3.5 s
    EXPECT_EQ(m.p_W(t), Eigen::Vector3d(4, 6, 5));
    EXPECT_EQ(m.v_W(t), Eigen::Vector3d::Zero());
    EXPECT_DOUBLE_EQ(m.yaw_rad(t), std::numbers::pi / 2);
  }
}

TEST(ObstacleMotion, LoopPeriodIsPerimeterOverSpeed) {
  const ObstacleMotion m(lShape(2.0, 1.0, true), 60.0, 1);
  EXPECT_DOUBLE_EQ(m.length_m(), 12.0);  // 3 + 4 + 5
  const double period_s = 12.0 / 2.0;
  for (double t = 1.0; t < 8.0; t += 0.37) {
    for (int lap = 1; lap <= 3; ++lap) {
      EXPECT_NEAR((m.p_W(t + lap * period_s) - m.p_W(t)).norm(), 0.0, 1e-9) << t;
    }
  }
  // The closing leg runs from (4, 6) back to (1, 2): at 1 + 3.5 + 1.25 s it is halfway.
  EXPECT_NEAR((m.p_W(5.75) - Eigen::Vector3d(2.5, 4, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.v_W(5.75) - Eigen::Vector3d(-1.2, -1.6, 0)).norm(), 0.0, 1e-12);
  // Not a point of a stationary lap: half a period away is elsewhere.
  EXPECT_GT((m.p_W(2.0 + period_s / 2) - m.p_W(2.0)).norm(), 1.0);
}

TEST(ObstacleMotion, VelocityIsSegmentDirectionTimesSpeed) {
  const ObstacleMotion m(lShape(2.0, 0.0, false), 60.0, 1);
  EXPECT_EQ(m.v_W(0.7), Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(m.v_W(2.0), Eigen::Vector3d(0, 2, 0));
  // The derivative of p_W, by a central difference inside a leg.
  const double h = 1e-4;
  EXPECT_NEAR(((m.p_W(2.3 + h) - m.p_W(2.3 - h)) / (2 * h) - m.v_W(2.3)).norm(), 0.0, 1e-8);
}

TEST(ObstacleMotion, YawIsTheLegsHorizontalHeadingAndSurvivesVerticalLegs) {
  DynamicObstacle o;
  o.waypoints_W = {{0, 0, 0}, {0, 2, 0}, {0, 2, 3}, {-2, 2, 3}};
  o.speed_mps = 1.0;
  const ObstacleMotion m(o, 60.0, 1);
  EXPECT_DOUBLE_EQ(m.yaw_rad(1.0), std::numbers::pi / 2);  // along +y
  EXPECT_DOUBLE_EQ(m.yaw_rad(3.5), std::numbers::pi / 2);  // climbing: kept
  EXPECT_DOUBLE_EQ(m.yaw_rad(6.0), std::numbers::pi);      // along -x
  EXPECT_EQ(m.v_W(3.5), Eigen::Vector3d(0, 0, 1));
}

TEST(ObstacleMotion, SingleWaypointIsStationary) {
  DynamicObstacle o;
  o.waypoints_W = {{3, 4, 5}};
  o.speed_mps = 5.0;
  o.loop = true;
  const ObstacleMotion m(o, 60.0, 1);
  for (double t : {0.0, 10.0, 1e6}) {
    EXPECT_EQ(m.p_W(t), Eigen::Vector3d(3, 4, 5));
    EXPECT_EQ(m.v_W(t), Eigen::Vector3d::Zero());
  }
}

TEST(ObstacleMotion, RandomWalkStaysInsideItsRegionAtItsSpeed) {
  const DynamicObstacle o = walk(1.5);
  const ObstacleMotion m(o, 120.0, 7);
  EXPECT_GE(m.length_m(), 1.5 * 120.0);
  EXPECT_GT(m.points_W().size(), 5u);
  EXPECT_EQ(m.p_W(0.0), o.waypoints_W[0]);
  for (std::size_t i = 1; i < m.points_W().size(); ++i) {
    EXPECT_TRUE(o.walk_region.contains(m.points_W()[i])) << i;
  }
  double speed_min = 1e9, speed_max = 0.0;
  for (double t = 0.0; t < 120.0; t += 0.01) {
    EXPECT_TRUE(o.walk_region.contains(m.p_W(t))) << t;  // the box is convex
    const double speed = m.v_W(t).norm();
    speed_min = std::min(speed_min, speed);
    speed_max = std::max(speed_max, speed);
  }
  EXPECT_NEAR(speed_min, 1.5, 1e-12);
  EXPECT_NEAR(speed_max, 1.5, 1e-12);
  // Path length from 10 s to 20 s by 1 ms chords: 15 m, less at most 3 mm per corner cut.
  double length_m = 0.0;
  for (int k = 0; k < 10000; ++k) {
    length_m += (m.p_W(10.0 + (k + 1) * 1e-3) - m.p_W(10.0 + k * 1e-3)).norm();
  }
  EXPECT_LE(length_m, 15.0 + 1e-9);
  EXPECT_GT(length_m, 15.0 - 0.03);
}

TEST(ObstacleMotion, RandomWalkIsDeterministicPerSeedAndDiffersAcrossSeeds) {
  const ObstacleMotion a(walk(1.0), 60.0, 42), b(walk(1.0), 60.0, 42), c(walk(1.0), 60.0, 43);
  ASSERT_EQ(a.points_W().size(), b.points_W().size());
  for (std::size_t i = 0; i < a.points_W().size(); ++i) {
    EXPECT_EQ(a.points_W()[i], b.points_W()[i]);
  }
  EXPECT_EQ(a.p_W(33.3), b.p_W(33.3));
  EXPECT_GT((a.p_W(30.0) - c.p_W(30.0)).norm(), 1e-3);
  EXPECT_NE(a.points_W()[1], c.points_W()[1]);
}

TEST(ObstacleMotion, RandomWalkInAPointRegionEndsAfterOneLeg) {
  DynamicObstacle o = walk(1.0);
  o.walk_region.min_W = o.walk_region.max_W = {3, 4, 0.5};
  const ObstacleMotion m(o, 60.0, 1);
  EXPECT_EQ(m.points_W().size(), 2u);
  EXPECT_DOUBLE_EQ(m.length_m(), 5.0);
  EXPECT_EQ(m.p_W(10.0), Eigen::Vector3d(3, 4, 0.5));
}

TEST(ObstacleMotion, RejectsInvalidInput) {
  DynamicObstacle o = lShape(1.0, 0.0, false);
  o.speed_mps = -1.0;
  EXPECT_THROW(ObstacleMotion(o, 60.0, 1), std::invalid_argument);
  o = lShape(1.0, 0.0, false);
  o.waypoints_W.clear();
  EXPECT_THROW(ObstacleMotion(o, 60.0, 1), std::invalid_argument);
  o = walk(1.0);
  o.walk_region.min_W.x() = 20.0;
  EXPECT_THROW(ObstacleMotion(o, 60.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
