#include "sim/flight/estimation_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stage_fixture.h"

namespace uavsim::sim {
namespace {

using testing::emptyScenario;

constexpr double kG = 9.80665;

// The true state of a vehicle on a circle of radius 2 m at 0.5 rad/s, yawing with it.
void circleAt(FlightData& d, double t) {
  const double w = 0.5, r = 2.0;
  d.t_s = t;
  d.x.p_W = Eigen::Vector3d(r * std::cos(w * t), r * std::sin(w * t), 5.0);
  d.x.v_W = Eigen::Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
  d.a_W = Eigen::Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
  d.x.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitZ()));
  d.x.omega_B = Eigen::Vector3d(0, 0, w);
}

TEST(EstimationStage, InTruthModeTheEstimateIsTheTrueStateAndTheSpecificForce) {
  Scenario s = emptyScenario();
  s.controller.estimator = Estimator::kTruth;
  s.disturbances.sensors.gps.sigma_m = 1.0;  // not used: the truth is given
  FlightData d;
  circleAt(d, 0.0);
  EstimationStage stage(s, d.x);
  for (int n = 0; n < 2000; n += 7) {
    d.n = n;
    circleAt(d, n * 1e-3);
    stage.update(d);
    EXPECT_EQ(d.estimate.p_W, d.x.p_W);
    EXPECT_EQ(d.estimate.v_W, d.x.v_W);
    EXPECT_EQ(d.estimate.omega_B, d.x.omega_B);
    EXPECT_NEAR(d.estimate.q_WB.angularDistance(d.x.q_WB), 0.0, 1e-12);
    // R_WB^T (a_W + g z_W).
    const Eigen::Vector3d f_B = d.x.q_WB.conjugate() * (d.a_W + Eigen::Vector3d(0, 0, kG));
    EXPECT_LT((d.estimate.f_B - f_B).norm(), 1e-12);
    stage.recordError(d);
  }
  EXPECT_FALSE(stage.rmse_m());  // no filter, no error to report
}

TEST(EstimationStage, TheEkfWithPerfectSensorsFollowsTheTruth) {
  Scenario s = emptyScenario();
  s.controller.estimator = Estimator::kEkf;
  FlightData d;
  circleAt(d, 0.0);
  EstimationStage stage(s, d.x);
  for (int n = 0; n <= 4000; ++n) {  // 4 s at 1 kHz
    d.n = n;
    circleAt(d, n * 1e-3);
    stage.update(d);
    if (n % 2 == 0) stage.recordError(d);
  }
  EXPECT_LT((d.estimate.p_W - d.x.p_W).norm(), 5e-3);
  EXPECT_LT((d.estimate.v_W - d.x.v_W).norm(), 2e-2);
  ASSERT_TRUE(stage.rmse_m());
  EXPECT_LT(*stage.rmse_m(), 5e-3);
}

TEST(EstimationStage, WithGpsNoiseTheEkfsErrorIsBelowAFixsAndOfItsOrder) {
  // At rest with a noise-free IMU: the filter averages the fixes, so its position error is
  // well below one fix's sigma, yet not zero (the fixes are all it has of the position).
  Scenario s = emptyScenario();
  s.controller.estimator = Estimator::kEkf;
  s.disturbances.sensors.gps.sigma_m = 0.5;
  s.disturbances.sensors.gps.rate_hz = 10.0;
  s.disturbances.sensors.imu.accel_noise_mps2 = 0.05;
  s.disturbances.sensors.imu.gyro_noise_radps = 0.002;
  FlightData d;
  d.x.p_W = Eigen::Vector3d(0, 0, 5);
  EstimationStage stage(s, d.x);
  for (int n = 0; n <= 20000; ++n) {  // 20 s: 200 fixes
    d.n = n;
    d.t_s = n * 1e-3;
    stage.update(d);
    if (n % 2 == 0) stage.recordError(d);
  }
  ASSERT_TRUE(stage.rmse_m());
  EXPECT_GT(*stage.rmse_m(), 0.02);
  EXPECT_LT(*stage.rmse_m(), 0.5);
}

}  // namespace
}  // namespace uavsim::sim
