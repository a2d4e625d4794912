#include "planning/trajectory.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace uavsim::planning {
namespace {

TEST(PolylineTrajectory, VisitsEveryWaypointAtRestAndHoldsTheEnds) {
  const std::vector<Eigen::Vector3d> wps{{0, 0, 10}, {3, 4, 10}, {3, 4, 22}};
  const PolylineTrajectory t(wps, {3.0, 2.0, 5.0}, 0.5);
  EXPECT_DOUBLE_EQ(t.length_m(), 5.0 + 12.0);
  const SmoothSpeedProfile first(5.0, 3.0, 2.0, 5.0);
  const auto corner = t.sample(first.duration_s());
  EXPECT_NEAR((corner.p_W - wps[1]).norm(), 0.0, 1e-12);
  EXPECT_NEAR(corner.v_W.norm(), 0.0, 1e-12);
  EXPECT_EQ(t.sample(-1.0).p_W, wps.front());
  EXPECT_EQ(t.sample(t.duration_s() + 5).p_W, wps.back());
  EXPECT_EQ(t.sample(1.0).yaw_rad, 0.5);
  // Along the first segment the motion is along its direction.
  const auto mid = t.sample(first.duration_s() / 2);
  EXPECT_NEAR(mid.v_W.normalized().dot(Eigen::Vector3d(0.6, 0.8, 0)), 1.0, 1e-12);
  EXPECT_NEAR(mid.p_W.z(), 10.0, 1e-12);
}

TEST(PolylineTrajectory, SingleWaypointIsAHold) {
  const PolylineTrajectory t({{1, 2, 3}}, {}, 0.0);
  EXPECT_EQ(t.duration_s(), 0.0);
  EXPECT_EQ(t.sample(3.0).p_W, Eigen::Vector3d(1, 2, 3));
  EXPECT_THROW(PolylineTrajectory({}, {}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::planning
