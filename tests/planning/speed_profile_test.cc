#include "planning/speed_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uavsim::planning {
namespace {

// Samples the profile densely and checks the limits, continuity and the derivative
// relations s' = v, v' = a by finite differences.
void checkProfile(double length, double v_max, double a_max, double j_max) {
  const SmoothSpeedProfile p(length, v_max, a_max, j_max);
  const double T = p.duration_s();
  const double h = 1e-4;
  EXPECT_LE(p.peakSpeed_mps(), v_max * (1 + 1e-12));
  EXPECT_LE(p.peakAccel_mps2(), a_max * (1 + 1e-12));
  EXPECT_LE(p.peakJerk_mps3(), j_max * (1 + 1e-12));
  for (double t = 0; t <= T; t += T / 2000) {
    const auto s = p.sample(t);
    ASSERT_LE(s.v_mps, v_max * (1 + 1e-9));
    ASSERT_GE(s.v_mps, -1e-12);
    ASSERT_LE(std::abs(s.a_mps2), a_max * (1 + 1e-9));
    ASSERT_GE(s.s_m, -1e-12);
    ASSERT_LE(s.s_m, length + 1e-9);
    if (t > h && t < T - h) {
      const auto before = p.sample(t - h), after = p.sample(t + h);
      ASSERT_NEAR((after.s_m - before.s_m) / (2 * h), s.v_mps, 1e-6);
      ASSERT_NEAR((after.v_mps - before.v_mps) / (2 * h), s.a_mps2, 1e-5);
      ASSERT_LE(std::abs(after.a_mps2 - before.a_mps2) / (2 * h), j_max * (1 + 1e-3));
    }
  }
  const auto end = p.sample(T);
  EXPECT_DOUBLE_EQ(end.s_m, length);
  EXPECT_EQ(end.v_mps, 0.0);
  const auto start = p.sample(0);
  EXPECT_EQ(start.s_m, 0.0);
  EXPECT_EQ(start.v_mps, 0.0);
  EXPECT_EQ(start.a_mps2, 0.0);
}

TEST(SmoothSpeedProfile, LongPathReachesTopSpeedWithinAllLimits) {
  checkProfile(36.4, 3.0, 2.0, 5.0);
  const SmoothSpeedProfile p(36.4, 3.0, 2.0, 5.0);
  EXPECT_DOUBLE_EQ(p.peakSpeed_mps(), 3.0);
  // Each pulse reaches 3 m/s with peak acceleration 2 m/s^2: T = 2 v / a = 3 s, and
  // covers v T / 2; the rest is cruise.
  EXPECT_NEAR(p.duration_s(), 2 * 3.0 + (36.4 - 3.0 * 3.0) / 3.0, 1e-12);
}

TEST(SmoothSpeedProfile, ShortPathIsLimitedByAcceleration) {
  checkProfile(2.0, 3.0, 2.0, 100.0);
  const SmoothSpeedProfile p(2.0, 3.0, 2.0, 100.0);
  EXPECT_NEAR(p.peakSpeed_mps(), std::sqrt(2.0 * 2.0 / 2.0), 1e-12);
  EXPECT_NEAR(p.peakAccel_mps2(), 2.0, 1e-12);
}

TEST(SmoothSpeedProfile, JerkLimitLengthensThePulses) {
  checkProfile(50.0, 3.0, 2.0, 0.5);
  const SmoothSpeedProfile p(50.0, 3.0, 2.0, 0.5);
  EXPECT_NEAR(p.peakJerk_mps3(), 0.5, 1e-12);
  EXPECT_LT(p.peakAccel_mps2(), 2.0);
}

TEST(SmoothSpeedProfile, ZeroLengthStaysPut) {
  const SmoothSpeedProfile p(0.0, 3.0, 2.0, 5.0);
  EXPECT_EQ(p.duration_s(), 0.0);
  EXPECT_EQ(p.sample(1.0).s_m, 0.0);
}

TEST(SmoothSpeedProfile, RejectsBadInput) {
  EXPECT_THROW(SmoothSpeedProfile(-1, 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(SmoothSpeedProfile(1, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(SmoothSpeedProfile(1, 1, -1, 1), std::invalid_argument);
  EXPECT_THROW(SmoothSpeedProfile(NAN, 1, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::planning
