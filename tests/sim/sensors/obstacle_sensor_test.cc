#include "sim/sensors/obstacle_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace uavsim::sim {
namespace {

ObstacleSensorParams params(double range_m, double sigma_m, double rate_hz) {
  ObstacleSensorParams p;
  p.range_m = range_m;
  p.sigma_m = sigma_m;
  p.rate_hz = rate_hz;
  return p;
}

TEST(ObstacleSensor, TracksOnlyObstaclesWithinRangeOfTheTrueVehicle) {
  ObstacleSensor sensor(params(15.0, 0.0, 20.0), 1);
  const Eigen::Vector3d p_true(0, 0, 10);
  // Obstacle 0 at 16 m, obstacle 1 at 14 m (from the true position, not the estimate).
  std::vector<TrackedTruth> truth = {{{16, 0, 10}, 0.3}, {{0, 14, 10}, 0.5}};
  ASSERT_TRUE(sensor.update(0.0, p_true, {0, 5, 10}, truth));
  ASSERT_EQ(sensor.tracks().size(), 1u);
  EXPECT_EQ(sensor.tracks()[0].id, 1);
  EXPECT_EQ(sensor.tracks()[0].radius_m, 0.5);
  // Relative measurement placed on the estimate: (0, 5, 10) + (0, 14, 0).
  EXPECT_EQ(sensor.tracks()[0].p_W, Eigen::Vector3d(0, 19, 10));
  // Obstacle 1 leaves range: its track is dropped at the next measurement.
  truth[1].p_W = {0, 15.5, 10};
  EXPECT_FALSE(sensor.update(0.01, p_true, p_true, truth));
  EXPECT_EQ(sensor.tracks().size(), 1u);
  EXPECT_TRUE(sensor.update(0.05, p_true, p_true, truth));
  EXPECT_TRUE(sensor.tracks().empty());
}

TEST(ObstacleSensor, MeasurementNoiseHasStdSigmaPerAxis) {
  // A new track starts at its first measurement: over many seeds, its error is the noise.
  const double sigma = 0.2;
  const int n = 4000;
  const Eigen::Vector3d p_true(1, 2, 3), p_est(1.5, 2, 3), p_obs(5, 2, 3);
  const Eigen::Vector3d expected = p_est + (p_obs - p_true);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  for (int seed = 1; seed <= n; ++seed) {
    ObstacleSensor sensor(params(15.0, sigma, 20.0), seed);
    sensor.update(0.0, p_true, p_est, {{p_obs, 0.3}});
    const Eigen::Vector3d e = sensor.tracks().at(0).p_W - expected;
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sum[i] / n, 0.0, 4 * sigma / std::sqrt(n));
    // The standard error of a std estimate is sigma / sqrt(2n): 1.1 % here.
    EXPECT_NEAR(std::sqrt(sum_sq[i] / n), sigma, 0.045 * sigma);
  }
}

TEST(ObstacleSensor, SteadyStatePositionNoiseIsTheAlphaBetaValue) {
  // Kalata: Var(p) / sigma^2 = (2 a^2 + b (2 - 3 a)) / (a (4 - 2 a - b)) = 0.196 (0.44^2).
  const double a = ObstacleSensor::kAlpha, b = ObstacleSensor::kBeta;
  const double ratio = (2 * a * a + b * (2 - 3 * a)) / (a * (4 - 2 * a - b));
  const double vratio = 2 * b * b / (a * (4 - 2 * a - b));  // Var(v) T^2 / sigma^2
  const double sigma = 0.1, rate = 20.0;
  ObstacleSensor sensor(params(30.0, sigma, rate), 5);
  const Eigen::Vector3d p_obs(3, -4, 12);
  double sum_sq_p = 0.0, sum_sq_v = 0.0;
  int n = 0;
  for (int k = 0; k < 200000; ++k) {
    const double t = k * 0.01;
    if (!sensor.update(t, {0, 0, 10}, {0, 0, 10}, {{p_obs, 0.3}}) || t < 5.0) continue;
    sum_sq_p += (sensor.tracks().at(0).p_W - p_obs).squaredNorm() / 3;
    sum_sq_v += sensor.tracks().at(0).v_W.squaredNorm() / 3;
    ++n;
  }
  EXPECT_GT(n, 39000);
  EXPECT_NEAR(std::sqrt(sum_sq_p / n), sigma * std::sqrt(ratio), 0.03 * sigma * std::sqrt(ratio));
  EXPECT_NEAR(std::sqrt(sum_sq_v / n), sigma * rate * std::sqrt(vratio),
              0.03 * sigma * rate * std::sqrt(vratio));
}

TEST(ObstacleSensor, VelocityOfAConstantVelocityObstacleConverges) {
  // The vehicle moves and its estimate is off by a constant bias: the relative
  // measurement still gives the obstacle's own velocity.
  const Eigen::Vector3d v_obs(2, -1, 0.5), v_veh(1, 0, 0), bias(0.3, -0.2, 0);
  for (double sigma : {0.0, 0.05}) {
    ObstacleSensor sensor(params(100.0, sigma, 20.0), 3);
    Eigen::Vector3d v_sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int k = 0; k <= 40000; ++k) {
      const double t = k * 0.001;
      const Eigen::Vector3d p_true = v_veh * t, p_obs = Eigen::Vector3d(5, 0, 0) + v_obs * t;
      sensor.update(t, p_true, p_true + bias, {{p_obs, 0.3}});
      const control::SensedObstacle& track = sensor.tracks().at(0);
      if (sigma == 0.0 && t >= 8.0) {
        ASSERT_NEAR((track.v_W - v_obs).norm(), 0.0, 1e-6) << t;
        // Extrapolated between measurements: on the truth at every step.
        ASSERT_NEAR((track.p_W - (p_obs + bias)).norm(), 0.0, 1e-6) << t;
      }
      if (t >= 10.0) {
        v_sum += track.v_W;
        ++n;
      }
    }
    // Noise 0.054 sigma rate = 0.054 m/s per sample, correlated over ~8 samples: the mean
    // of 600 samples is good to about 0.01 m/s.
    EXPECT_NEAR((v_sum / n - v_obs).norm(), 0.0, sigma == 0.0 ? 1e-9 : 0.03) << sigma;
  }
}

TEST(ObstacleSensor, MeasuresAtMultiplesOfItsPeriod) {
  ObstacleSensor sensor(params(15.0, 0.0, 20.0), 1);
  std::vector<int> steps;
  for (int k = 0; k < 1000; ++k) {
    if (sensor.update(k * 0.001, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {})) {
      steps.push_back(k);
    }
  }
  ASSERT_EQ(steps.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(steps[i], 50 * i);
  // Coarse steps (0.07 s) take one measurement each when a sample time has passed.
  ObstacleSensor coarse(params(15.0, 0.0, 20.0), 1);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  int measured = 0;
  for (int k = 0; k < 100; ++k) measured += coarse.update(k * 0.07, zero, zero, {}) ? 1 : 0;
  EXPECT_EQ(measured, 100);
}

TEST(ObstacleSensor, ObstacleBackInRangeStartsAFreshTrack) {
  ObstacleSensor sensor(params(15.0, 0.0, 20.0), 1);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // Moving at 10 m/s along x: in range for the first second.
  for (int k = 0; k <= 1000; ++k) {
    sensor.update(k * 0.001, zero, zero, {{{k * 0.01, 0, 0}, 0.3}});
  }
  ASSERT_EQ(sensor.tracks().size(), 1u);
  EXPECT_GT(sensor.tracks()[0].v_W.x(), 5.0);
  sensor.update(1.05, zero, zero, {{{16, 0, 0}, 0.3}});
  EXPECT_TRUE(sensor.tracks().empty());
  sensor.update(1.10, zero, zero, {{{4, 0, 0}, 0.3}});
  ASSERT_EQ(sensor.tracks().size(), 1u);
  EXPECT_EQ(sensor.tracks()[0].p_W, Eigen::Vector3d(4, 0, 0));
  EXPECT_EQ(sensor.tracks()[0].v_W, zero);
}

TEST(ObstacleSensor, NoisyTracksStillLetTheReactiveLayerDodge) {
  // The closed loop of the flight without its dynamics: a vehicle that follows the adjusted
  // reference exactly (2 m/s along x) and a 0.5 m sphere crossing at 3 m/s along y timed to
  // hit it, seen only through the sensor. The velocity noise, extrapolated 2 s ahead, is
  // what threatens the dodge (the target is 2.5 m, safety plus margin): with alpha = 0.5
  // the worst of these seeds at sigma 0.2 comes within 0.65 m.
  const control::ReactiveParams reactive;
  for (double sigma : {0.05, 0.2}) {
    double worst_m = std::numeric_limits<double>::infinity();
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      ObstacleSensor sensor(params(15.0, sigma, 20.0), seed);
      control::ReactiveAvoidance layer(reactive);
      control::ReferencePoint ref;
      const Eigen::Vector3d p0_obs(20, -30, 10), v_obs(0, 3, 0);
      std::vector<TrackedTruth> truth = {{p0_obs, 0.5}};
      for (int k = 0; k <= 8000; ++k) {  // 500 Hz control, 1 kHz physics
        const double t = k * 0.002;
        for (double tp : {t, t + 0.001}) {
          truth[0].p_W = p0_obs + v_obs * tp;
          sensor.update(tp, ref.p_W, ref.p_W, truth);
        }
        control::ReferencePoint global;
        global.p_W = {2 * t, 0, 10};
        global.v_W = {2, 0, 0};
        ref = layer.adjust(global, ref.p_W, ref.v_W, sensor.tracks(), 0.002);
        worst_m = std::min(
            worst_m, (ref.p_W - (p0_obs + v_obs * t)).norm() - 0.5 - reactive.vehicle_radius_m);
      }
    }
    EXPECT_GT(worst_m, 0.75 * reactive.safety_radius_m) << sigma;
  }
}

TEST(ObstacleSensor, RejectsInvalidParameters) {
  EXPECT_THROW(ObstacleSensor(params(15.0, 0.05, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(ObstacleSensor(params(-1.0, 0.05, 20.0), 1), std::invalid_argument);
  EXPECT_THROW(ObstacleSensor(params(15.0, -0.1, 20.0), 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
