#include "sim/flight/flight_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavsim::sim {
namespace {

TEST(FlightMetrics, TrackingAndYawStatisticsOfAKnownErrorSequence) {
  FlightMetrics m(0.01, false);
  // |e| = 5, 0, 13, 0 (3-4-5 and 5-12-13 triangles); yaw errors -0.2, 0.1, 0.3, 0 (absolute).
  m.addControlStep(0.000, Eigen::Vector3d(3, 4, 0), -0.2);
  m.addControlStep(0.002, Eigen::Vector3d(0, 0, 0), 0.1);
  m.addControlStep(0.004, Eigen::Vector3d(0, 5, -12), 0.3);
  m.addControlStep(0.006, Eigen::Vector3d(0, 0, 0), 0.0);
  EXPECT_EQ(m.tracking().count(), 4u);
  EXPECT_DOUBLE_EQ(m.tracking().mean(), 18.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.tracking().rms(), std::sqrt((25.0 + 169.0) / 4.0));
  EXPECT_DOUBLE_EQ(m.tracking().max(), 13.0);
  EXPECT_DOUBLE_EQ(m.yaw().mean(), 0.6 / 4.0);
  EXPECT_DOUBLE_EQ(m.yaw().rms(), std::sqrt((0.04 + 0.01 + 0.09) / 4.0));
  EXPECT_DOUBLE_EQ(m.yaw().max(), 0.3);
  EXPECT_FALSE(m.finalRmse_m());  // not a land mission
}

TEST(FlightMetrics, JerkOfAQuadraticVelocityIsItsConstantThirdDerivative) {
  const double h_s = 0.01;
  FlightMetrics m(h_s, false);
  // v(t) = v0 + a t + j t^2 / 2 along a fixed direction: the jerk is j at every sample.
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, 2) / 3.0;
  const double j = 4.0;
  for (int k = 0; k < 50; ++k) {
    const double t = k * h_s;
    m.addLoggedVelocity(dir * (0.5 + 1.5 * t + 0.5 * j * t * t));
  }
  EXPECT_EQ(m.jerk().count(), 48u);  // a central difference needs a sample either side
  EXPECT_NEAR(m.jerk().mean_mps3(), j, 1e-6);
  EXPECT_NEAR(m.jerk().max_mps3(), j, 1e-6);
  // A velocity step of dv between two samples: the second difference is dv / h^2, then -dv / h^2.
  FlightMetrics step(h_s, false);
  for (int k = 0; k < 10; ++k) step.addLoggedVelocity(Eigen::Vector3d(k < 5 ? 0.0 : 0.1, 0, 0));
  EXPECT_NEAR(step.jerk().max_mps3(), 0.1 / (h_s * h_s), 1e-6);
  EXPECT_NEAR(step.jerk().mean_mps3(), 2.0 * 0.1 / (h_s * h_s) / 8.0, 1e-6);
}

TEST(FlightMetrics, EnergyIsPowerIntegratedOverTheSteps) {
  FlightMetrics m(0.01, false);
  for (int k = 0; k < 1000; ++k) m.addEnergy(300.0 + 0.1 * k, 1e-3);
  EXPECT_NEAR(m.energy_J(), 300.0 + 0.1 * 999.0 / 2.0, 1e-9);
}

TEST(FlightMetrics, TheFinalWindowKeepsTheLastTwoSecondsOfErrors) {
  FlightMetrics m(0.01, true);
  // 5 s of control steps at 500 Hz: error (30, 40, 50) until 3 s, then horizontal (3, 4) and
  // vertical 2: the window [3, 5] s holds only the second part.
  for (int k = 0; k <= 2500; ++k) {
    const double t = k * 0.002;
    m.addControlStep(t, t < 3.0 - 1e-9 ? Eigen::Vector3d(30, 40, 50) : Eigen::Vector3d(3, 4, -2),
                     0.0);
  }
  ASSERT_TRUE(m.finalRmse_m());
  EXPECT_NEAR(m.finalRmse_m()->first, 5.0, 1e-9);
  EXPECT_NEAR(m.finalRmse_m()->second, 2.0, 1e-9);
  // The large error held one step longer, to 3 s itself: that step is in the window.
  FlightMetrics wider(0.01, true);
  for (int k = 0; k <= 2500; ++k) {
    const double t = k * 0.002;
    wider.addControlStep(
        t, t < 3.002 - 1e-9 ? Eigen::Vector3d(30, 40, 50) : Eigen::Vector3d(3, 4, -2), 0.0);
  }
  EXPECT_GT(wider.finalRmse_m()->first, 5.0);
}

}  // namespace
}  // namespace uavsim::sim
