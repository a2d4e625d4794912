#include "planning/leg_sequence_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "planning/speed_profile.h"

namespace uavsim::planning {
namespace {

TEST(LegSequenceTrajectory, FliesTheLegsInTurnHoldingAndTurningBetweenThem) {
  const SpeedLimits limits{2.0, 1.0, 5.0};
  auto a = std::make_shared<PolylineTrajectory>(std::vector<Eigen::Vector3d>{{0, 0, 1}, {10, 0, 1}},
                                                limits, 0.0);
  auto b = std::make_shared<PolylineTrajectory>(
      std::vector<Eigen::Vector3d>{{10, 0, 1}, {10, 5, 1}}, limits, M_PI / 2);
  const LegSequenceTrajectory::YawLimits yaw{1.0, 2.0, 10.0};
  const LegSequenceTrajectory t({{a, 3.0, M_PI / 2}, {b, 0.0, std::nullopt}}, yaw);
  ASSERT_EQ(t.legCount(), 2u);
  // A turn of pi/2 rest to rest within the yaw limits is shorter than the 3 s hold.
  const double turn_s = SmoothSpeedProfile(M_PI / 2, 1.0, 2.0, 10.0).duration_s();
  ASSERT_LT(turn_s, 3.0);
  EXPECT_DOUBLE_EQ(t.arrival_s(0), a->duration_s());
  EXPECT_DOUBLE_EQ(t.departure_s(0), a->duration_s() + 3.0);
  EXPECT_DOUBLE_EQ(t.duration_s(), a->duration_s() + 3.0 + b->duration_s());
  EXPECT_DOUBLE_EQ(t.length_m(), 15.0);
  // Through the hold: at rest at the first leg's end, the yaw going from 0 to pi/2.
  for (double dt : {0.0, 0.5, 1.0, turn_s, 2.99}) {
    const TrajectorySample p = t.sample(t.arrival_s(0) + dt);
    EXPECT_NEAR((p.p_W - Eigen::Vector3d(10, 0, 1)).norm(), 0.0, 1e-12) << dt;
    EXPECT_NEAR(p.v_W.norm(), 0.0, 1e-12) << dt;
  }
  EXPECT_NEAR(t.sample(t.arrival_s(0)).yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(t.sample(t.arrival_s(0) + turn_s / 2).yaw_rad, M_PI / 4, 1e-9);
  EXPECT_NEAR(t.sample(t.arrival_s(0) + turn_s).yaw_rad, M_PI / 2, 1e-9);
  EXPECT_NEAR(t.endYaw_rad(0), M_PI / 2, 1e-15);
  // The second leg as flown on its own, shifted in time.
  for (double s : {0.0, 1.0, 2.5, b->duration_s()}) {
    const TrajectorySample p = t.sample(t.departure_s(0) + s);
    EXPECT_NEAR((p.p_W - b->sample(s).p_W).norm(), 0.0, 1e-12) << s;
    EXPECT_NEAR((p.v_W - b->sample(s).v_W).norm(), 0.0, 1e-12) << s;
  }
  EXPECT_NEAR((t.sample(1e6).p_W - Eigen::Vector3d(10, 5, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.sample(-1.0).p_W - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
}

TEST(LegSequenceTrajectory, AYawTurnLongerThanTheDwellLengthensTheHold) {
  auto a = std::make_shared<PolylineTrajectory>(std::vector<Eigen::Vector3d>{{0, 0, 1}, {1, 0, 1}},
                                                SpeedLimits{}, 0.0);
  const LegSequenceTrajectory t({{a, 0.0, -3.0}}, {});
  const double turn_s = SmoothSpeedProfile(3.0, 1.0, 2.0, 10.0).duration_s();
  EXPECT_NEAR(t.duration_s(), a->duration_s() + turn_s, 1e-12);
  EXPECT_NEAR(t.sample(t.duration_s()).yaw_rad, -3.0, 1e-9);
  // The shorter way round: from 0 to -3 rad, not +3.28.
  EXPECT_LT(t.sample(a->duration_s() + turn_s / 2).yaw_rad, 0.0);
}

TEST(LegSequenceTrajectory, RefusesNoLegsAndNegativeHolds) {
  auto a = std::make_shared<PolylineTrajectory>(std::vector<Eigen::Vector3d>{{0, 0, 1}, {1, 0, 1}},
                                                SpeedLimits{}, 0.0);
  EXPECT_THROW(LegSequenceTrajectory({}, {}), std::invalid_argument);
  EXPECT_THROW(LegSequenceTrajectory({{a, -1.0, std::nullopt}}, {}), std::invalid_argument);
  EXPECT_THROW(LegSequenceTrajectory({{nullptr, 0.0, std::nullopt}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::planning
