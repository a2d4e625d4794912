#include "sim/sensors/gps_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace uavsim::sim {
namespace {

GpsParams gps(double sigma_m, double rate_hz, double latency_s, double walk) {
  GpsParams p;
  p.sigma_m = sigma_m;
  p.rate_hz = rate_hz;
  p.latency_s = latency_s;
  p.bias_walk_m_per_sqrt_s = walk;
  return p;
}

Eigen::Vector3d movingTruth(double t) { return {3.0 * t, 2.0 * std::sin(t), 10.0 - 0.5 * t}; }

TEST(GpsSensor, NoiseHasZeroMeanAndSigma) {
  const double sigma = 0.7;
  GpsSensor sensor(gps(sigma, 10.0, 0.0, 0.0), 42);
  const Eigen::Vector3d truth(1.0, -2.0, 30.0);
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  int fixes = 0;
  for (int i = 0; fixes < n; ++i) {  // 100 Hz steps
    const auto fix = sensor.update(i * 0.01, truth);
    if (!fix) continue;
    const Eigen::Vector3d e = fix->p_W - truth;
    sum += e;
    sum_sq += e.cwiseProduct(e);
    ++fixes;
  }
  // Five standard errors: sigma / sqrt(n) for the mean, about sigma / sqrt(2 n) for the std.
  for (int a = 0; a < 3; ++a) {
    const double mean = sum[a] / n;
    const double std = std::sqrt(sum_sq[a] / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 5.0 * sigma / std::sqrt(n)) << "axis " << a;
    EXPECT_NEAR(std, sigma, 5.0 * sigma / std::sqrt(2.0 * n)) << "axis " << a;
  }
}

TEST(GpsSensor, FixesComeAtTheRate) {
  GpsSensor sensor(gps(0.5, 10.0, 0.0, 0.0), 1);
  int fixes = 0;
  std::vector<double> times;
  for (int i = 0; i < 10000; ++i) {  // 10 s of 1 kHz steps, t in [0, 10)
    const double t = i * 0.001;
    if (const auto fix = sensor.update(t, movingTruth(t))) {
      ++fixes;
      times.push_back(fix->t_measured_s);
    }
  }
  EXPECT_EQ(fixes, 100);
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], k * 0.1, 1e-9);
}

TEST(GpsSensor, LatencyDelaysDeliveryAndKeepsTheMeasuredPosition) {
  const double latency = 0.137;  // not a multiple of the fix interval
  GpsSensor sensor(gps(0.0, 5.0, latency, 0.0), 1);
  int fixes = 0;
  for (int i = 0; i < 5000; ++i) {
    const double t = i * 0.001;
    const auto fix = sensor.update(t, movingTruth(t));
    if (!fix) continue;
    ++fixes;
    // Delivered on the first step at or after t_measured + latency, 1 ms steps.
    EXPECT_GE(t, fix->t_measured_s + latency - 1e-9);
    EXPECT_LT(t, fix->t_measured_s + latency + 0.001 - 1e-9);
    EXPECT_NEAR(std::fmod(fix->t_measured_s + 1e-9, 0.2), 0.0, 1e-8);
    EXPECT_NEAR((fix->p_W - movingTruth(fix->t_measured_s)).norm(), 0.0, 1e-12);
    EXPECT_GT((fix->p_W - movingTruth(t)).norm(), 0.3);  // the truth has moved on
  }
  EXPECT_EQ(fixes, 25);  // measured at 0, 0.2, ..., 4.8, all delivered by 4.937
}

TEST(GpsSensor, LatencyOfWholeStepsMatchesExactly) {
  GpsSensor sensor(gps(0.0, 10.0, 0.1, 0.0), 1);
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 0.001;
    if (const auto fix = sensor.update(t, movingTruth(t))) {
      EXPECT_NEAR(fix->t_measured_s + 0.1, t, 1e-9);
      EXPECT_EQ(fix->p_W, movingTruth(fix->t_measured_s));
    }
  }
}

TEST(GpsSensor, SeveralDueAtOneStepReturnsTheNewest) {
  GpsSensor sensor(gps(0.0, 10.0, 0.25, 0.0), 1);
  EXPECT_FALSE(sensor.update(0.0, movingTruth(0.0)));
  EXPECT_FALSE(sensor.update(0.1, movingTruth(0.1)));
  EXPECT_FALSE(sensor.update(0.2, movingTruth(0.2)));
  // Fixes from 0, 0.1 and 0.2 are due by 0.45; 0.5 measures one more, due at 0.75.
  const auto fix = sensor.update(0.5, movingTruth(0.5));
  ASSERT_TRUE(fix);
  EXPECT_NEAR(fix->t_measured_s, 0.2, 1e-12);
  EXPECT_FALSE(sensor.update(0.6, movingTruth(0.6)));
  const auto next = sensor.update(0.75, movingTruth(0.75));
  ASSERT_TRUE(next);
  EXPECT_NEAR(next->t_measured_s, 0.5, 1e-12);
}

TEST(GpsSensor, ZeroSigmaIsExact) {
  GpsSensor sensor(gps(0.0, 20.0, 0.0, 0.0), 9);
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.001;
    if (const auto fix = sensor.update(t, movingTruth(t))) {
      EXPECT_EQ(fix->p_W, movingTruth(t));
    }
  }
}

TEST(GpsSensor, SameSeedSameNumbersOtherSeedOthers) {
  const GpsParams p = gps(0.4, 10.0, 0.05, 0.1);
  GpsSensor a(p, 7), b(p, 7), c(p, 8);
  int compared = 0;
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 0.001;
    const auto fa = a.update(t, movingTruth(t));
    const auto fb = b.update(t, movingTruth(t));
    const auto fc = c.update(t, movingTruth(t));
    ASSERT_EQ(fa.has_value(), fb.has_value());
    ASSERT_EQ(fa.has_value(), fc.has_value());
    if (!fa) continue;
    EXPECT_EQ(fa->p_W, fb->p_W);
    EXPECT_EQ(fa->t_measured_s, fb->t_measured_s);
    EXPECT_GT((fa->p_W - fc->p_W).norm(), 1e-6);
    ++compared;
  }
  EXPECT_EQ(compared, 30);
}

TEST(GpsSensor, BiasWalkVarianceGrowsLinearly) {
  // Var(b(t)) = walk^2 t per axis, over many independent receivers.
  const double walk = 0.2;
  const int receivers = 2000;
  const std::vector<double> checks_s = {2.5, 10.0};
  std::vector<double> sum_sq(checks_s.size(), 0.0);
  for (int r = 0; r < receivers; ++r) {
    GpsSensor sensor(gps(0.0, 10.0, 0.0, walk), 1000 + r);
    for (int i = 0; i <= 100; ++i) {  // 10 Hz steps to 10 s
      const double t = i * 0.1;
      const auto fix = sensor.update(t, Eigen::Vector3d::Zero());
      ASSERT_TRUE(fix);
      EXPECT_EQ(fix->p_W, sensor.bias_W());  // sigma 0: a fix is truth + bias
      for (std::size_t c = 0; c < checks_s.size(); ++c) {
        if (std::abs(t - checks_s[c]) < 1e-9) sum_sq[c] += fix->p_W.squaredNorm();
      }
    }
  }
  for (std::size_t c = 0; c < checks_s.size(); ++c) {
    const int n = 3 * receivers;  // three independent axes each
    const double expected = walk * walk * checks_s[c];
    // The sample variance of n normals has standard error var * sqrt(2 / n).
    EXPECT_NEAR(sum_sq[c] / n, expected, 5.0 * expected * std::sqrt(2.0 / n))
        << "at " << checks_s[c] << " s";
  }
}

TEST(GpsSensor, RejectsInvalidParameters) {
  EXPECT_THROW(GpsSensor(gps(0.1, 0.0, 0.0, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(GpsSensor(gps(-0.1, 10.0, 0.0, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(GpsSensor(gps(0.1, 10.0, -0.1, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(GpsSensor(gps(0.1, 10.0, 0.0, NAN), 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
