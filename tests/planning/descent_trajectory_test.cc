#include "planning/descent_trajectory.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace uavsim::planning {
namespace {

TEST(DescentTrajectory, HoldsThenGoesStraightDownAtTheDescentSpeedToTheBottom) {
  const Eigen::Vector3d top_W(3, 4, 5);
  const DescentTrajectory d(top_W, 1.0, 2.0, 0.7, 0.25, 1.0, 5.0);
  EXPECT_DOUBLE_EQ(d.descentStart_s(), 2.0);
  EXPECT_DOUBLE_EQ(d.length_m(), 4.0);
  for (double t : {0.0, 1.0, 2.0}) {
    const TrajectorySample s = d.sample(t);
    EXPECT_EQ(s.p_W, top_W) << t;
    EXPECT_EQ(s.v_W, Eigen::Vector3d::Zero()) << t;
    EXPECT_DOUBLE_EQ(s.yaw_rad, 0.7);
  }
  // Mid-descent: straight down (x, y unchanged) at exactly the descent speed.
  const TrajectorySample mid = d.sample(d.descentStart_s() + 0.5 * (d.duration_s() - 2.0));
  EXPECT_DOUBLE_EQ(mid.p_W.x(), 3.0);
  EXPECT_DOUBLE_EQ(mid.p_W.y(), 4.0);
  EXPECT_NEAR(mid.v_W.z(), -0.25, 1e-12);
  EXPECT_NEAR(mid.a_W.norm(), 0.0, 1e-12);
  // 4 m at 0.25 m/s is 16 s, plus half of each speed ramp's time lost.
  EXPECT_GT(d.duration_s() - 2.0, 16.0);
  EXPECT_LT(d.duration_s() - 2.0, 17.0);
  const TrajectorySample end = d.sample(d.duration_s() + 1.0);
  EXPECT_NEAR(end.p_W.z(), 1.0, 1e-12);
  EXPECT_NEAR(end.v_W.norm(), 0.0, 1e-12);
}

TEST(DescentTrajectory, RejectsABottomAboveTheTopAndANegativeHold) {
  EXPECT_THROW(DescentTrajectory({0, 0, 1}, 2.0, 0.0, 0.0, 0.25, 1.0, 5.0), std::invalid_argument);
  EXPECT_THROW(DescentTrajectory({0, 0, 3}, 2.0, -1.0, 0.0, 0.25, 1.0, 5.0), std::invalid_argument);
  EXPECT_THROW(DescentTrajectory({0, 0, 3}, 2.0, 0.0, 0.0, 0.0, 1.0, 5.0), std::invalid_argument);
}

TEST(ChainedTrajectory, PlaysTheSecondFromTheEndOfTheFirst) {
  const PolylineTrajectory first({{0, 0, 5}, {4, 0, 5}}, SpeedLimits{}, 0.0);
  const DescentTrajectory second({4, 0, 5}, 1.0, 1.0, 0.0, 0.5, 1.0, 5.0);
  const ChainedTrajectory chain(first, second);
  EXPECT_DOUBLE_EQ(chain.duration_s(), first.duration_s() + second.duration_s());
  EXPECT_DOUBLE_EQ(chain.length_m(), 8.0);
  const double split = first.duration_s();
  EXPECT_EQ(chain.sample(0.5 * split).p_W, first.sample(0.5 * split).p_W);
  EXPECT_EQ(chain.sample(split + 3.0).p_W, second.sample(3.0).p_W);
  // Continuous at the seam.
  EXPECT_NEAR((chain.sample(split - 1e-9).p_W - chain.sample(split).p_W).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace uavsim::planning
