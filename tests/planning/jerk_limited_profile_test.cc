#include "planning/jerk_limited_profile.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::planning {
namespace {

TEST(SpeedChange, TrapezoidalAndTriangularAccelerationByHand) {
  // 0 -> 3 m/s at 2 m/s^2 and 5 m/s^3: the acceleration saturates (3 >= 2^2 / 5): jerk for
  // 0.4 s, hold for 3/2 - 0.4 = 1.1 s, jerk for 0.4 s; 1.9 s, covering 1.5 * 1.9 m.
  const SpeedChange up = speedChange(0.0, 3.0, 2.0, 5.0);
  EXPECT_DOUBLE_EQ(up.jerk_time_s, 0.4);
  EXPECT_NEAR(up.accel_time_s, 1.1, 1e-15);
  EXPECT_NEAR(up.duration_s(), 1.9, 1e-15);
  EXPECT_NEAR(speedChangeDistance_m(0.0, 3.0, 2.0, 5.0), 1.5 * 1.9, 1e-14);
  // 1 -> 1.2 m/s: below 0.8 m/s of change the acceleration peaks at sqrt(0.2 * 5) = 1 m/s^2
  // after sqrt(0.2 / 5) = 0.2 s.
  const SpeedChange small = speedChange(1.2, 1.0, 2.0, 5.0);
  EXPECT_NEAR(small.jerk_time_s, 0.2, 1e-15);
  EXPECT_EQ(small.accel_time_s, 0.0);
  EXPECT_EQ(small.sign, -1.0);
  // Integrated, each ends at its target speed with zero acceleration.
  JerkProfile p(0.0);
  appendSpeedChange(p, up);
  EXPECT_NEAR(p.end().v, 3.0, 1e-12);
  EXPECT_NEAR(p.end().a, 0.0, 1e-12);
  EXPECT_NEAR(p.end().s, 1.5 * 1.9, 1e-12);
  EXPECT_NEAR(p.sample(0.2).a, 1.0, 1e-12);  // halfway up the first jerk phase
  EXPECT_NEAR(p.sample(1.0).a, 2.0, 1e-12);  // holding
  EXPECT_THROW(speedChange(-1.0, 1.0, 2.0, 5.0), std::invalid_argument);
  EXPECT_THROW(speedChange(0.0, 1.0, 0.0, 5.0), std::invalid_argument);
}

TEST(StretchProfile, JoinsItsEndSpeedsOverItsLengthWithinTheLimits) {
  for (const double length : {0.3, 2.0, 4.0, 25.0}) {
    for (const auto& [v_in, v_out] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {0.0, 1.0}, {1.0, 0.7}}) {
      if (speedChangeDistance_m(v_in, v_out, 2.0, 5.0) > length) continue;
      const JerkProfile p = stretchProfile(length, v_in, v_out, 3.0, 2.0, 5.0);
      EXPECT_NEAR(p.end().s, length, 1e-9);
      EXPECT_NEAR(p.end().v, v_out, 1e-9);
      EXPECT_NEAR(p.end().a, 0.0, 1e-9);
      for (double t = 0; t <= p.duration_s(); t += 1e-3) {
        const JerkProfile::State x = p.sample(t);
        ASSERT_LE(x.v, 3.0 + 1e-12);
        ASSERT_GE(x.v, -1e-12);
        ASSERT_LE(std::abs(x.a), 2.0 + 1e-12);
        ASSERT_LE(std::abs(x.j), 5.0);
      }
    }
  }
  EXPECT_THROW(stretchProfile(0.1, 3.0, 0.0, 3.0, 2.0, 5.0), std::invalid_argument);
}

TEST(FastestSpeedWithin, IsTheLargestSpeedWhoseChangeFits) {
  const double v = fastestSpeedWithin(2.0, 0.0, 3.0, 2.0, 5.0);
  EXPECT_NEAR(speedChangeDistance_m(v, 0.0, 2.0, 5.0), 2.0, 1e-9);
  EXPECT_EQ(fastestSpeedWithin(100.0, 0.0, 3.0, 2.0, 5.0), 3.0);
  EXPECT_EQ(fastestSpeedWithin(0.0, 1.0, 0.5, 2.0, 5.0), 0.5);  // already below the other end
}

}  // namespace
}  // namespace uavsim::planning
