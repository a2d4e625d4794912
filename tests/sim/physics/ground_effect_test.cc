#include "sim/physics/ground_effect.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavsim::sim {
namespace {

double cheesemanBennett(double R, double z) { return 1.0 / (1.0 - std::pow(R / (4.0 * z), 2)); }

TEST(GroundEffect, FollowsCheesemanBennettShiftedToVanishAtFiveRadii) {
  const double R = 0.127;
  const double shift = cheesemanBennett(R, 5.0 * R) - 1.0;  // 1/399
  EXPECT_NEAR(shift, 1.0 / 399.0, 1e-15);
  for (double z_over_R : {0.5, 0.75, 1.0, 2.0, 3.0, 4.9}) {
    EXPECT_NEAR(GroundEffect::factor(R, z_over_R * R), cheesemanBennett(R, z_over_R * R) - shift,
                1e-12)
        << z_over_R;
  }
  // At one radius: 1 / (1 - 1/16) = 16/15.
  EXPECT_NEAR(GroundEffect::factor(R, R), 16.0 / 15.0 - shift, 1e-12);
  EXPECT_DOUBLE_EQ(GroundEffect::factor(R, 5.0 * R), 1.0);
  EXPECT_DOUBLE_EQ(GroundEffect::factor(R, 10.0), 1.0);
  // Clamped below half a radius (4/3 there), and off without rotors.
  EXPECT_DOUBLE_EQ(GroundEffect::factor(R, 0.01), GroundEffect::factor(R, 0.5 * R));
  EXPECT_NEAR(GroundEffect::factor(R, 0.5 * R), 4.0 / 3.0 - shift, 1e-12);
  EXPECT_DOUBLE_EQ(GroundEffect::factor(0.0, 0.1), 1.0);
}

TEST(GroundEffect, UsesTheHighestSurfaceBelowEachRotor) {
  VehicleParams v;  // f450: rotors 0.159 m from the centre along x and y
  // A pad with its top at 0.5 m, covering every rotor of a vehicle centred on it
  // (|x|, |y| = 0.159), on the ground at 0.
  const GroundEffect ge(v, 0.0, {{{-0.2, -0.2}, {0.2, 0.2}, 0.5}});
  const double off = v.arm_length_m / std::sqrt(2.0);
  ASSERT_LT(off, 0.2);

  // Centred over the pad at 0.7 m: every hub 0.2 m above the pad's top.
  Eigen::Vector4d f = ge.factors({0, 0, 0.7}, Eigen::Quaterniond::Identity());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(f[k], GroundEffect::factor(v.rotor_radius_m, 0.2), 1e-12);

  // Shifted +x by 0.3 m: the front rotors (0 and 3, x > 0) are off the pad, over the ground.
  f = ge.factors({0.3, 0, 0.7}, Eigen::Quaterniond::Identity());
  EXPECT_DOUBLE_EQ(f[0], GroundEffect::factor(v.rotor_radius_m, 0.7));
  EXPECT_DOUBLE_EQ(f[3], GroundEffect::factor(v.rotor_radius_m, 0.7));
  EXPECT_NEAR(f[1], GroundEffect::factor(v.rotor_radius_m, 0.2), 1e-12);
  EXPECT_NEAR(f[2], GroundEffect::factor(v.rotor_radius_m, 0.2), 1e-12);

  // Rolled by 10 degrees about x: the left rotors (y > 0) rise by off * sin(10 deg).
  const Eigen::Quaterniond roll(Eigen::AngleAxisd(10.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()));
  f = ge.factors({0, 0, 0.7}, roll);
  const double rise = off * std::sin(10.0 * M_PI / 180.0);
  EXPECT_NEAR(f[0], GroundEffect::factor(v.rotor_radius_m, 0.2 + rise), 1e-12);
  EXPECT_NEAR(f[2], GroundEffect::factor(v.rotor_radius_m, 0.2 - rise), 1e-12);

  // High up: none.
  EXPECT_EQ(ge.factors({0, 0, 10}, Eigen::Quaterniond::Identity()), Eigen::Vector4d::Ones());
}

}  // namespace
}  // namespace uavsim::sim
