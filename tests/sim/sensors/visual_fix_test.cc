// The camera-based position fixes of disturbances.sensors.preset: visual (GpsSensor with
// range-dependent noise and dropouts).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/sensors/gps_sensor.h"

namespace uavsim::sim {
namespace {

// Fixes over n seconds at 1 kHz steps, at a fixed true position.
std::vector<GpsFix> fixes(const GpsParams& p, const Eigen::Vector3d& truth, double seconds,
                          std::uint64_t seed = 7) {
  GpsSensor sensor(p, seed);
  std::vector<GpsFix> out;
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
    if (auto f = sensor.update(i * 0.001, truth)) out.push_back(*f);
  }
  return out;
}

double sampleSigma(const std::vector<GpsFix>& f, const Eigen::Vector3d& truth) {
  double sum_sq = 0.0;
  for (const GpsFix& x : f) sum_sq += (x.p_W - truth).squaredNorm();
  return std::sqrt(sum_sq / (3.0 * static_cast<double>(f.size())));
}

TEST(VisualFix, NoiseGrowsWithHeightAsSigmaPlusSigmaPerMetre) {
  GpsParams p = visualPositionFix();
  p.dropout_probability = 0.0;
  for (const double z : {2.0, 10.0, 30.0}) {
    const Eigen::Vector3d truth(5.0, -3.0, z);
    const std::vector<GpsFix> f = fixes(p, truth, 400.0);  // 10,000 fixes
    const double expected = p.sigma_m + p.sigma_per_m * z;
    // The sample sigma of 30,000 deviates: standard error sigma / sqrt(60,000); 5 of them.
    EXPECT_NEAR(sampleSigma(f, truth), expected, 5.0 * expected / std::sqrt(60000.0)) << z;
    EXPECT_DOUBLE_EQ(f.front().sigma_m, expected);
  }
}

TEST(VisualFix, DropoutsLoseTheExpectedFractionInBursts) {
  const GpsParams p = visualPositionFix();
  const std::vector<GpsFix> f = fixes(p, Eigen::Vector3d(0, 0, 10), 2000.0);  // 50,000 frames
  const double frames = 2000.0 * p.rate_hz;
  // A renewal process: a frame outside an outage starts one (itself lost) of mean L frames
  // with probability q, so the delivered fraction is (1 - q) / (1 - q + q L).
  const double q = p.dropout_probability, L = p.dropout_mean_fixes;
  const double expected_delivered = (1.0 - q) / (1.0 - q + q * L);
  EXPECT_NEAR(static_cast<double>(f.size()) / frames, expected_delivered, 0.01);
  // Gaps come in bursts: an outage may follow another at once (probability q), so a gap
  // holds 1 / (1 - q) outages, L / (1 - q) frames, on average.
  double gap_frames = 0.0;
  int gaps = 0;
  for (std::size_t i = 1; i < f.size(); ++i) {
    const double missing = std::round((f[i].t_measured_s - f[i - 1].t_measured_s) * p.rate_hz) - 1;
    if (missing > 0) {
      gap_frames += missing;
      ++gaps;
    }
  }
  ASSERT_GT(gaps, 100);
  EXPECT_NEAR(gap_frames / gaps, L / (1.0 - q), 0.05 * L);
}

TEST(VisualFix, LatencyAndRateAreTheCamera) {
  const GpsParams p = visualPositionFix();
  GpsSensor sensor(p, 3);
  double first_delivery = -1.0;
  for (int i = 0; i < 1000 && first_delivery < 0; ++i) {
    if (auto f = sensor.update(i * 0.001, Eigen::Vector3d(0, 0, 10))) {
      first_delivery = i * 0.001;
      EXPECT_NEAR(f->t_measured_s, 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(first_delivery, p.latency_s, 1e-9);
  EXPECT_DOUBLE_EQ(p.rate_hz, 25.0);
}

TEST(VisualFix, WithoutDropoutsAndRangeNoiseTheFixesAreTheGpsOnes) {
  // Dropouts draw from a generator of their own: the noise of a fix does not depend on them.
  GpsParams plain;
  plain.sigma_m = 0.1;
  plain.rate_hz = 25.0;
  GpsParams lossy = plain;
  lossy.dropout_probability = 0.3;
  lossy.dropout_mean_fixes = 2.0;
  const Eigen::Vector3d truth(1, 2, 3);
  const std::vector<GpsFix> a = fixes(plain, truth, 20.0);
  const std::vector<GpsFix> b = fixes(lossy, truth, 20.0);
  ASSERT_LT(b.size(), a.size());
  std::size_t j = 0;
  for (const GpsFix& x : b) {
    while (j < a.size() && a[j].t_measured_s < x.t_measured_s) ++j;
    ASSERT_LT(j, a.size());
    EXPECT_EQ(a[j].p_W, x.p_W);
  }
}

TEST(VisualFix, RejectsInvalidDropouts) {
  GpsParams p = visualPositionFix();
  p.dropout_probability = 1.0;
  EXPECT_THROW(GpsSensor(p, 1), std::invalid_argument);
  p = visualPositionFix();
  p.dropout_mean_fixes = 0.5;
  EXPECT_THROW(GpsSensor(p, 1), std::invalid_argument);
  p = visualPositionFix();
  p.sigma_per_m = -0.1;
  EXPECT_THROW(GpsSensor(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
