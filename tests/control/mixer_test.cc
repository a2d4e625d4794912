#include "control/mixer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uavsim::control {
namespace {

// f450: arm 0.225 m, km / kf = 2e-7 / 1.25e-5 = 0.016 m, rotors 0..15 N.
constexpr double kArm = 0.225;
constexpr double kC = 0.016;
constexpr double kHover = 2.5 * 9.80665;       // m g, N
const double kD = kArm / std::numbers::sqrt2;  // moment arm about x and y

Mixer f450() { return Mixer(kArm, kC, 0.0, 15.0); }

TEST(MixerTest, AllocationTimesInverseIsIdentity) {
  for (const Mixer& mixer : {f450(), Mixer(0.5, 0.03, 1.0, 40.0)}) {
    EXPECT_TRUE((mixer.allocation() * mixer.allocationInverse()).isIdentity(1e-12));
    EXPECT_TRUE((mixer.allocationInverse() * mixer.allocation()).isIdentity(1e-12));
  }
}

TEST(MixerTest, AllocationColumnsFollowFromRotorGeometry) {
  const Mixer mixer = f450();
  // Front-left, rear-left, rear-right, front-right in FLU.
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d r_B = mixer.rotorPosition_B(k);
    EXPECT_NEAR(r_B.x(), sx[k] * kD, 1e-15);
    EXPECT_NEAR(r_B.y(), sy[k] * kD, 1e-15);
    // Unit thrust along +z_B at r_B: moment r x z, drag torque -spin c about z.
    const Eigen::Vector3d moment =
        r_B.cross(Eigen::Vector3d::UnitZ()) + Eigen::Vector3d(0, 0, -Mixer::spin(k) * kC);
    const Eigen::Vector4d expected(1.0, moment.x(), moment.y(), moment.z());
    EXPECT_TRUE(mixer.allocation().col(k).isApprox(expected, 1e-14)) << "rotor " << k;
  }
  EXPECT_EQ(Mixer::spin(0), 1.0);
  EXPECT_EQ(Mixer::spin(1), -1.0);
  EXPECT_EQ(Mixer::spin(2), 1.0);
  EXPECT_EQ(Mixer::spin(3), -1.0);
}

TEST(MixerTest, HoverGivesAQuarterOfWeightPerRotor) {
  const MixerOutput out = f450().mix(kHover, Eigen::Vector3d::Zero());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(out.rotor_thrust_N[k], 6.12915625, 1e-12);
  EXPECT_FALSE(out.saturated);
  EXPECT_NEAR(out.collective_N, kHover, 1e-12);
}

TEST(MixerTest, PureYawMomentSpeedsUpTheClockwiseRotors) {
  // +Mz (counter-clockwise torque on the body) comes from the drag of rotors spinning
  // clockwise (1, 3): they speed up by Mz / (4 c) = 0.1 / 0.064 = 1.5625 N, 0 and 2 slow.
  const MixerOutput out = f450().mix(kHover, Eigen::Vector3d(0, 0, 0.1));
  const double q = kHover / 4.0;
  EXPECT_NEAR(out.rotor_thrust_N[0], q - 1.5625, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N[1], q + 1.5625, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N[2], q - 1.5625, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N[3], q + 1.5625, 1e-12);
  EXPECT_FALSE(out.saturated);
}

TEST(MixerTest, RollAndPitchMomentsUseTheLeftAndRearRotors) {
  const Mixer mixer = f450();
  const double q = kHover / 4.0;
  const double delta = 0.2 / (4.0 * kD);
  // +Mx (left side up): left rotors 0 and 1 push harder.
  const MixerOutput roll = mixer.mix(kHover, Eigen::Vector3d(0.2, 0, 0));
  EXPECT_TRUE(roll.rotor_thrust_N.isApprox(
      Eigen::Vector4d(q + delta, q + delta, q - delta, q - delta), 1e-12));
  // +My (nose down): rear rotors 1 and 2 push harder.
  const MixerOutput pitch = mixer.mix(kHover, Eigen::Vector3d(0, 0.2, 0));
  EXPECT_TRUE(pitch.rotor_thrust_N.isApprox(
      Eigen::Vector4d(q - delta, q + delta, q + delta, q - delta), 1e-12));
}

TEST(MixerTest, FeasibleDemandsAreRealisedExactly) {
  const Mixer mixer = f450();
  const Eigen::Vector3d moments[] = {{0.3, -0.2, 0.05}, {-1.0, 0.5, -0.1}, {0.0, 2.0, 0.2}};
  for (const Eigen::Vector3d& m : moments) {
    const MixerOutput out = mixer.mix(30.0, m);
    ASSERT_FALSE(out.saturated);
    EXPECT_TRUE((mixer.allocation() * out.rotor_thrust_N)
                    .isApprox(Eigen::Vector4d(30.0, m.x(), m.y(), m.z()), 1e-12));
  }
}

TEST(MixerTest, SaturationGivesUpYawFirst) {
  const Mixer mixer = f450();
  // Yaw of 1 N m needs +-15.6 N per rotor; around 6.13 N only +-6.13 fit.
  const Eigen::Vector3d demand(0.0, 0.0, 1.0);
  const MixerOutput out = mixer.mix(kHover, demand);
  EXPECT_TRUE(out.saturated);
  EXPECT_NEAR(out.collective_N, kHover, 1e-12);
  EXPECT_NEAR(out.moment_B_Nm.x(), 0.0, 1e-12);
  EXPECT_NEAR(out.moment_B_Nm.y(), 0.0, 1e-12);
  // All the room there is: rotors 0 and 2 at 0 N, 1 and 3 at 2 m g / 4; Mz = 4 c m g / 4.
  EXPECT_NEAR(out.moment_B_Nm.z(), kC * kHover, 1e-12);
  EXPECT_NEAR(out.yaw_fraction, kC * kHover / 1.0, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N[0], 0.0, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N[1], kHover / 2.0, 1e-12);
  EXPECT_EQ(out.roll_pitch_fraction, 1.0);

  // With roll as well, roll and collective stay exact and yaw takes what is left.
  const MixerOutput both = mixer.mix(kHover, Eigen::Vector3d(0.5, 0.0, 1.0));
  EXPECT_NEAR(both.collective_N, kHover, 1e-12);
  EXPECT_NEAR(both.moment_B_Nm.x(), 0.5, 1e-12);
  EXPECT_NEAR(both.moment_B_Nm.y(), 0.0, 1e-12);
  EXPECT_GT(both.moment_B_Nm.z(), 0.0);
  EXPECT_LT(both.moment_B_Nm.z(), out.moment_B_Nm.z());
}

TEST(MixerTest, CollectiveShiftsToKeepRollPitch) {
  const Mixer mixer = f450();
  // 58 N (14.5 per rotor) plus roll 1 N m (+-1/(4d) = +-1.5713 N): the left rotors would
  // need 16.07 N, so the collective comes down by 4 * 1.0713 N and roll stays exact.
  const double delta = 1.0 / (4.0 * kD);
  const MixerOutput high = mixer.mix(58.0, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_TRUE(high.saturated);
  EXPECT_NEAR(high.moment_B_Nm.x(), 1.0, 1e-12);
  EXPECT_NEAR(high.collective_N, 4.0 * (15.0 - delta), 1e-12);
  EXPECT_NEAR(high.rotor_thrust_N[0], 15.0, 1e-12);
  // 2 N (0.5 per rotor): the right rotors would go negative; the collective goes up.
  const MixerOutput low = mixer.mix(2.0, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_TRUE(low.saturated);
  EXPECT_NEAR(low.moment_B_Nm.x(), 1.0, 1e-12);
  EXPECT_NEAR(low.collective_N, 4.0 * delta, 1e-12);
  EXPECT_NEAR(low.rotor_thrust_N[2], 0.0, 1e-12);
  // A collective beyond the rotors' range is cut to it.
  const MixerOutput over = mixer.mix(70.0, Eigen::Vector3d::Zero());
  EXPECT_TRUE(over.saturated);
  EXPECT_NEAR(over.collective_N, 60.0, 1e-12);
}

TEST(MixerTest, RollPitchWiderThanTheRangeIsScaledKeepingDirection) {
  const Mixer mixer = f450();
  // Mx = 10, My = 5 N m needs a spread far beyond 15 N: scale both by the same factor.
  const MixerOutput out = mixer.mix(kHover, Eigen::Vector3d(10.0, 5.0, 0.0));
  EXPECT_TRUE(out.saturated);
  EXPECT_LT(out.roll_pitch_fraction, 1.0);
  EXPECT_NEAR(out.moment_B_Nm.x() / out.moment_B_Nm.y(), 2.0, 1e-12);
  EXPECT_NEAR(out.moment_B_Nm.x(), 10.0 * out.roll_pitch_fraction, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N.maxCoeff(), 15.0, 1e-12);
  EXPECT_NEAR(out.rotor_thrust_N.minCoeff(), 0.0, 1e-12);
  // The per-rotor roll/pitch pattern of (10, 5) N m is (5, 15, -5, -15) / (4 d), a
  // spread of 30 / (4 d) N; the 15 N range fixes the fraction at 2 d.
  EXPECT_NEAR(out.roll_pitch_fraction, 15.0 / (30.0 / (4.0 * kD)), 1e-12);
}

TEST(MixerTest, RejectsInvalidGeometryAndRange) {
  EXPECT_THROW(Mixer(0.0, kC, 0.0, 15.0), std::invalid_argument);
  EXPECT_THROW(Mixer(kArm, -1.0, 0.0, 15.0), std::invalid_argument);
  EXPECT_THROW(Mixer(kArm, kC, 5.0, 5.0), std::invalid_argument);
  EXPECT_THROW(Mixer(kArm, kC, -1.0, 15.0), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::control
