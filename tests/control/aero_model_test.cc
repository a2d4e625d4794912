#include "control/aero_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavsim::control {
namespace {

TEST(AeroModelTest, EachTermHasTheFormOfFourRotorsAndTheBody) {
  const VehicleConfig c;
  const double w = 700.0;
  const Eigen::Vector3d v(4.0, -3.0, 1.5);
  const Eigen::Vector3d omega(0.2, -0.4, 0.6);
  const AeroWrench a = aeroWrench_B(c, v, w, omega);
  const double speed = v.norm();
  EXPECT_DOUBLE_EQ(a.force_B.x(), -4 * 2.44e-4 * w * 4.0 - 0.10 * speed * 4.0);
  EXPECT_DOUBLE_EQ(a.force_B.y(), -4 * 2.44e-4 * w * -3.0 - 0.10 * speed * -3.0);
  EXPECT_DOUBLE_EQ(a.force_B.z(), -4 * 4.75e-4 * w * 1.5 - 0.15 * speed * 1.5 + 4 * 5.47e-3 * 25.0);
  // Flapping: flying forward pitches the nose up (negative about y_B); the rotation's damping
  // opposes it, with each hub at arm length L on the diagonals (sum of y_k^2 = 2 L^2).
  const double L2 = 0.225 * 0.225;
  EXPECT_NEAR(a.moment_B.x(), 4 * 7.3e-6 * w * -3.0 - 2 * 4.75e-4 * w * L2 * 0.2, 1e-15);
  EXPECT_NEAR(a.moment_B.y(), -4 * 7.3e-6 * w * 4.0 - 2 * 4.75e-4 * w * L2 * -0.4, 1e-15);
  EXPECT_NEAR(a.moment_B.z(), -4 * 2.44e-4 * w * L2 * 0.6, 1e-15);

  VehicleConfig off = c;
  off.body_drag_N_per_mps2.setZero();
  off.rotor_drag_kg_per_rad = off.induced_inflow_kg_per_rad = off.translational_lift_kg_per_m =
      off.flapping_kgm_per_rad = 0.0;
  const AeroWrench none = aeroWrench_B(off, v, w, omega);
  EXPECT_EQ(none.force_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(none.moment_B, Eigen::Vector3d::Zero());
}

TEST(AeroModelTest, JacobianIsTheSlopeOfTheForce) {
  const VehicleConfig c;
  const double w = 650.0;
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(4.0, -3.0, 1.5), Eigen::Vector3d(-0.2, 0.1, -2.0),
        Eigen::Vector3d(9.0, 0.0, 0.0)}) {
    const Eigen::Matrix3d J = aeroForceJacobian_B(c, v, w);
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6;
      const Eigen::Vector3d dv = h * Eigen::Vector3d::Unit(j);
      const Eigen::Vector3d slope = (aeroWrench_B(c, v + dv, w, Eigen::Vector3d::Zero()).force_B -
                                     aeroWrench_B(c, v - dv, w, Eigen::Vector3d::Zero()).force_B) /
                                    (2 * h);
      EXPECT_NEAR((J.col(j) - slope).norm(), 0.0, 1e-7) << "column " << j;
    }
  }
  // At rest only the rotor terms have a slope: 4 k_d w horizontally, 4 k_z w vertically.
  const Eigen::Matrix3d J0 = aeroForceJacobian_B(c, Eigen::Vector3d::Zero(), w);
  EXPECT_TRUE(J0.isApprox(Eigen::Vector3d(-4 * 2.44e-4 * w, -4 * 2.44e-4 * w, -4 * 4.75e-4 * w)
                              .asDiagonal()
                              .toDenseMatrix(),
                          1e-12));
}

TEST(AeroModelTest, RotorSpeedOfACollective) {
  const VehicleConfig c;
  EXPECT_NEAR(rotorSpeed_radps(c, c.hoverThrust_N()), 700.23746, 1e-5);  // docs/vehicle.md
  EXPECT_EQ(rotorSpeed_radps(c, -1.0), 0.0);
}

}  // namespace
}  // namespace uavsim::control
