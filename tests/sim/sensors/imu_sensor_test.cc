#include "sim/sensors/imu_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace uavsim::sim {
namespace {

ImuParams imu(double rate_hz, double gyro, double accel, double gyro_walk, double accel_walk) {
  ImuParams p;
  p.rate_hz = rate_hz;
  p.gyro_noise_radps = gyro;
  p.accel_noise_mps2 = accel;
  p.gyro_bias_walk = gyro_walk;
  p.accel_bias_walk = accel_walk;
  return p;
}

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

TEST(ImuSensor, LevelAtRestReadsPlusGravity) {
  ImuSensor sensor(imu(500.0, 0.0, 0.0, 0.0, 0.0), 3);
  const auto sample = sensor.update(0.0, Eigen::Quaterniond::Identity(), kZero, kZero);
  ASSERT_TRUE(sample);
  EXPECT_EQ(sample->f_B, Eigen::Vector3d(0.0, 0.0, 9.80665));
  EXPECT_EQ(sample->omega_B, kZero);
  EXPECT_DOUBLE_EQ(sample->dt_s, 1.0 / 500.0);
}

TEST(ImuSensor, RotatedAttitudeReadsRTransposeOfAMinusG) {
  ImuSensor sensor(imu(200.0, 0.0, 0.0, 0.0, 0.0), 3);
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()));
  const Eigen::Vector3d omega_B(0.3, -1.2, 2.0), a_W(1.5, -0.5, 2.0);
  const auto sample = sensor.update(0.0, q_WB, omega_B, a_W);
  ASSERT_TRUE(sample);
  const Eigen::Vector3d expected =
      q_WB.toRotationMatrix().transpose() * (a_W - Eigen::Vector3d(0, 0, -9.80665));
  EXPECT_NEAR((sample->f_B - expected).norm(), 0.0, 1e-12);
  EXPECT_EQ(sample->omega_B, omega_B);
  // Pitched up 90 degrees about y at rest: gravity's reaction is along -x_B.
  const Eigen::Quaterniond pitched(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  ImuSensor other(imu(200.0, 0.0, 0.0, 0.0, 0.0), 3);
  EXPECT_NEAR(
      (other.update(0.0, pitched, kZero, kZero)->f_B - Eigen::Vector3d(-9.80665, 0, 0)).norm(), 0.0,
      1e-12);
}

TEST(ImuSensor, SamplesComeAtTheRateWithTheirDt) {
  ImuSensor sensor(imu(500.0, 0.01, 0.1, 0.0, 0.0), 3);
  int samples = 0;
  double last_t = -1.0;
  for (int i = 0; i < 10000; ++i) {  // 10 s of 1 kHz steps, t in [0, 10)
    const double t = i * 0.001;
    const auto sample = sensor.update(t, Eigen::Quaterniond::Identity(), kZero, kZero);
    if (!sample) continue;
    EXPECT_NEAR(sample->t_s, samples * 0.002, 1e-9);
    if (samples > 0) {
      EXPECT_NEAR(sample->dt_s, sample->t_s - last_t, 1e-15);
    }
    EXPECT_NEAR(sample->dt_s, 0.002, 1e-9);
    last_t = sample->t_s;
    ++samples;
  }
  EXPECT_EQ(samples, 5000);
}

TEST(ImuSensor, NoiseStdPerAxisIsThePerSampleSigma) {
  const double gyro = 0.003, accel = 0.05;
  ImuSensor sensor(imu(500.0, gyro, accel, 0.0, 0.0), 11);
  const Eigen::Vector3d omega_B(0.1, 0.2, -0.3);
  const int n = 40000;
  Eigen::Vector3d sum_g = kZero, sq_g = kZero, sum_a = kZero, sq_a = kZero;
  for (int k = 0; k < n; ++k) {
    const auto s = sensor.update(k * 0.002, Eigen::Quaterniond::Identity(), omega_B, kZero);
    ASSERT_TRUE(s);
    const Eigen::Vector3d eg = s->omega_B - omega_B;
    const Eigen::Vector3d ea = s->f_B - Eigen::Vector3d(0, 0, 9.80665);
    sum_g += eg;
    sq_g += eg.cwiseProduct(eg);
    sum_a += ea;
    sq_a += ea.cwiseProduct(ea);
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum_g[a] / n, 0.0, 5.0 * gyro / std::sqrt(n));
    EXPECT_NEAR(sum_a[a] / n, 0.0, 5.0 * accel / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sq_g[a] / n), gyro, 5.0 * gyro / std::sqrt(2.0 * n));
    EXPECT_NEAR(std::sqrt(sq_a[a] / n), accel, 5.0 * accel / std::sqrt(2.0 * n));
  }
}

TEST(ImuSensor, BiasWalkVarianceIsWalkSquaredTimesTime) {
  const double gyro_walk = 0.01, accel_walk = 0.05, t_end = 4.0;
  const int sensors = 1500;
  double sq_g = 0.0, sq_a = 0.0;
  for (int s = 0; s < sensors; ++s) {
    ImuSensor sensor(imu(100.0, 0.0, 0.0, gyro_walk, accel_walk), 500 + s);
    for (int k = 0; k <= 400; ++k) {
      const auto sample = sensor.update(k * 0.01, Eigen::Quaterniond::Identity(), kZero, kZero);
      ASSERT_TRUE(sample);
      // Zero noise: the readings are truth + bias.
      EXPECT_EQ(sample->omega_B, sensor.gyroBias_B());
    }
    sq_g += sensor.gyroBias_B().squaredNorm();
    sq_a += sensor.accelBias_B().squaredNorm();
  }
  const int n = 3 * sensors;
  const double var_g = gyro_walk * gyro_walk * t_end, var_a = accel_walk * accel_walk * t_end;
  EXPECT_NEAR(sq_g / n, var_g, 5.0 * var_g * std::sqrt(2.0 / n));
  EXPECT_NEAR(sq_a / n, var_a, 5.0 * var_a * std::sqrt(2.0 / n));
}

TEST(ImuSensor, SameSeedSameNumbersOtherSeedOthers) {
  const ImuParams p = imu(500.0, 0.01, 0.1, 0.001, 0.01);
  ImuSensor a(p, 5), b(p, 5), c(p, 6);
  for (int k = 0; k < 100; ++k) {
    const double t = k * 0.002;
    const auto sa = a.update(t, Eigen::Quaterniond::Identity(), kZero, kZero);
    const auto sb = b.update(t, Eigen::Quaterniond::Identity(), kZero, kZero);
    const auto sc = c.update(t, Eigen::Quaterniond::Identity(), kZero, kZero);
    ASSERT_TRUE(sa && sb && sc);
    EXPECT_EQ(sa->omega_B, sb->omega_B);
    EXPECT_EQ(sa->f_B, sb->f_B);
    EXPECT_NE(sa->omega_B, sc->omega_B);
    EXPECT_NE(sa->f_B, sc->f_B);
  }
}

TEST(ImuSensor, RejectsInvalidParameters) {
  EXPECT_THROW(ImuSensor(imu(0.0, 0, 0, 0, 0), 1), std::invalid_argument);
  EXPECT_THROW(ImuSensor(imu(500.0, -1, 0, 0, 0), 1), std::invalid_argument);
  EXPECT_THROW(ImuSensor(imu(500.0, 0, INFINITY, 0, 0), 1), std::invalid_argument);
  EXPECT_THROW(ImuSensor(imu(500.0, 0, 0, 0, -0.1), 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
