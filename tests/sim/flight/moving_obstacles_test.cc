#include "sim/flight/moving_obstacles.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/flight/stage_fixture.h"

namespace uavsim::sim {
namespace {

using testing::emptyScenario;
using testing::physicsOf;

DynamicObstacle bird(const std::string& name, std::vector<Eigen::Vector3d> waypoints_W,
                     double speed_mps, double start_s) {
  DynamicObstacle o;
  o.name = name;
  o.radius_m = 0.4;
  o.waypoints_W = std::move(waypoints_W);
  o.speed_mps = speed_mps;
  o.start_s = start_s;
  return o;
}

TEST(MovingObstacles, AStraightMoverIsAtStartPlusVelocityTimesTimeAfterItsStart) {
  Scenario s = emptyScenario();
  const Eigen::Vector3d a(-5, 1, 4), b(7, -4, 4);  // 13 m apart
  s.disturbances.dynamic_obstacles.push_back(bird("b", {a, b}, 2.0, 1.5));
  PhysicsWorld physics = physicsOf(s);
  MovingObstacles moving(s, physics);
  ASSERT_FALSE(moving.empty());
  const Eigen::Vector3d v_W = 2.0 * (b - a) / 13.0;
  for (const double t : {0.0, 1.0, 1.5, 2.0, 4.25, 8.0}) {  // waits until 1.5 s, arrives at 8 s
    moving.moveTo(t, physics);
    const Eigen::Vector3d expected = a + v_W * std::max(0.0, t - 1.5);
    EXPECT_LT((moving.poses_W()[0].translation() - expected).norm(), 1e-9) << t;
    EXPECT_LT((moving.truths()[0].p_W - expected).norm(), 1e-9) << t;
  }
  moving.moveTo(20.0, physics);  // stopped at the end
  EXPECT_LT((moving.poses_W()[0].translation() - b).norm(), 1e-9);
  // Heading along the motion.
  moving.moveTo(3.0, physics);
  const Eigen::Vector3d x_W = moving.poses_W()[0].linear().col(0);
  EXPECT_LT((x_W - (b - a).normalized()).norm(), 1e-9);
}

TEST(MovingObstacles, AWaypointMoverKeepsItsSpeedAroundACorner) {
  Scenario s = emptyScenario();
  s.disturbances.dynamic_obstacles.push_back(
      bird("corner", {{0, 0, 3}, {6, 0, 3}, {6, 8, 3}}, 1.5, 0.0));
  PhysicsWorld physics = physicsOf(s);
  MovingObstacles moving(s, physics);
  const double dt = 0.01;
  double path_m = 0.0;
  moving.moveTo(0.0, physics);
  Eigen::Vector3d prev = moving.poses_W()[0].translation();
  for (int k = 1; k <= 900; ++k) {  // 9 s: 13.5 m of the 14 m path
    moving.moveTo(k * dt, physics);
    const Eigen::Vector3d p = moving.poses_W()[0].translation();
    const double step_m = (p - prev).norm();
    // A chord across the corner is shorter than the arc; elsewhere exactly speed * dt.
    if (std::abs(k * dt - 4.0) > dt) {
      EXPECT_NEAR(step_m / dt, 1.5, 1e-9) << k;
    }
    path_m += step_m;
    prev = p;
  }
  EXPECT_NEAR(path_m, 13.5, 1e-2);
  EXPECT_LT((prev - Eigen::Vector3d(6, 7.5, 3)).norm(), 1e-9);  // 6 m, then 7.5 m of the 8
}

TEST(MovingObstacles, ItsClearanceIsTheDistanceToTheSphereLessTheVehicleRadius) {
  Scenario s = emptyScenario();
  s.disturbances.dynamic_obstacles.push_back(bird("b", {{0, 0, 4}, {10, 0, 4}}, 1.0, 0.0));
  PhysicsWorld physics = physicsOf(s);
  MovingObstacles moving(s, physics);
  moving.moveTo(2.0, physics);         // at (2, 0, 4)
  const Eigen::Vector3d p_W(2, 3, 8);  // 5 m from the centre
  const std::optional<double> c = moving.clearance().query(p_W, moving.poses_W(), 2.0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(*c, 5.0 - 0.4 - s.vehicle.collision_radius_m, 1e-6);
}

}  // namespace
}  // namespace uavsim::sim
