#include "sim/sensors/range_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/sensors/gps_options.h"
#include "sim/sensors/obstacle_sensor_options.h"
#include "tests/refusal_cases.h"

namespace uavsim::sim {
namespace range_sensor_test {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(RangeSensor, RangeNoiseHasZeroMeanAndSigmaAndDropoutItsRate) {
  RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kLidar);
  p.sigma_m = 0.05;
  p.dropout = 0.2;
  RangeSensor sensor(p, 7);
  const double truth_m = 12.0;
  const std::vector<double> truth(static_cast<std::size_t>(p.beamCount()), truth_m);
  std::vector<RangeReturn> out;
  double sum = 0.0, sum_sq = 0.0;
  long hits = 0, dropouts = 0, beams = 0;
  for (int scan = 0; scan < 10; ++scan) {
    sensor.measure(truth, out);
    for (const RangeReturn& r : out) {
      ++beams;
      if (r.kind == RangeReturn::Kind::kDropout) {
        ++dropouts;
        continue;
      }
      ASSERT_EQ(r.kind, RangeReturn::Kind::kHit);
      const double e = r.range_m - truth_m;
      sum += e;
      sum_sq += e * e;
      ++hits;
    }
  }
  const double mean = sum / hits;
  const double sd = std::sqrt(sum_sq / hits - mean * mean);
  // Five standard errors of each estimate.
  EXPECT_NEAR(mean, 0.0, 5.0 * p.sigma_m / std::sqrt(hits));
  EXPECT_NEAR(sd, p.sigma_m, 5.0 * p.sigma_m / std::sqrt(2.0 * hits));
  const double rate = static_cast<double>(dropouts) / beams;
  EXPECT_NEAR(rate, p.dropout, 5.0 * std::sqrt(p.dropout * (1 - p.dropout) / beams));
}

TEST(RangeSensor, NothingWithinRangeIsFreeSpaceToMaxRangeAndTheBlindZoneNoReturn) {
  RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kDepth);
  RangeSensor sensor(p, 1);
  std::vector<RangeReturn> out;
  sensor.measure({std::numeric_limits<double>::infinity(), 0.1, 5.0}, out);
  EXPECT_EQ(out[0].kind, RangeReturn::Kind::kNoHit);
  EXPECT_EQ(out[0].range_m, p.max_range_m);
  EXPECT_EQ(out[1].kind, RangeReturn::Kind::kDropout);  // inside min_range 0.3 m
  EXPECT_EQ(out[2].kind, RangeReturn::Kind::kHit);
}

TEST(RangeSensor, LidarBeamsSpanItsRingsAndAFullTurn) {
  const RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kLidar);
  const RangeSensor sensor(p, 1);
  ASSERT_EQ(sensor.beams_S().size(), 16u * 180u);
  double lowest = 1.0, highest = -1.0;
  for (const Eigen::Vector3d& b : sensor.beams_S()) {
    EXPECT_NEAR(b.norm(), 1.0, 1e-12);
    lowest = std::min(lowest, b.z());
    highest = std::max(highest, b.z());
  }
  EXPECT_NEAR(std::asin(lowest), -15.0 * kDeg, 1e-12);
  EXPECT_NEAR(std::asin(highest), 15.0 * kDeg, 1e-12);
  // Consecutive azimuths of a ring are 2 deg apart, around the whole turn.
  const Eigen::Vector3d& a = sensor.beams_S()[0];
  const Eigen::Vector3d& b = sensor.beams_S()[1];
  EXPECT_NEAR(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2.0 * kDeg, 1e-12);
}

TEST(RangeSensor, DepthPixelsSpanTheCameraFieldOfView) {
  const RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kDepth);
  const RangeSensor sensor(p, 1);
  ASSERT_EQ(sensor.beams_S().size(), 64u * 48u);
  // The first pixel is the top left one: its centre half a pixel inside the field's corner.
  const Eigen::Vector3d& c = sensor.beams_S().front();
  EXPECT_NEAR(c.y() / c.x(), std::tan(43.5 * kDeg) * (1.0 - 1.0 / 64.0), 1e-12);
  EXPECT_NEAR(c.z() / c.x(), std::tan(29.0 * kDeg) * (1.0 - 1.0 / 48.0), 1e-12);
}

TEST(RangeSensor, PresetsHaveTheRealSensorsDensities) {
  // A VLP-16: 16 rings, 0.2 deg between azimuths, 288,000 beams a second.
  const RangeSensorParams v = rangeSensorPreset(RangeSensorPreset::kVlp16);
  EXPECT_EQ(presetType(RangeSensorPreset::kVlp16), RangeSensorType::kLidar);
  const RangeSensor lidar(v, 1);
  ASSERT_EQ(lidar.beams_S().size(), 16u * 1800u);
  EXPECT_EQ(static_cast<double>(lidar.beams_S().size()) * v.rate_hz, 288000.0);
  const Eigen::Vector3d& a = lidar.beams_S()[0];
  const Eigen::Vector3d& b = lidar.beams_S()[1];
  EXPECT_NEAR(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 0.2 * kDeg, 1e-12);
  // A D435 at 640 x 480, 30 Hz: each pixel's divergence its angle.
  const RangeSensorParams d = rangeSensorPreset(RangeSensorPreset::kD435);
  EXPECT_EQ(presetType(RangeSensorPreset::kD435), RangeSensorType::kDepth);
  const RangeSensor depth(d, 1);
  ASSERT_EQ(depth.beams_S().size(), 640u * 480u);
  EXPECT_EQ(d.rate_hz, 30.0);
  EXPECT_NEAR(d.beam_divergence_rad, 87.0 * kDeg / 640.0, 1e-15);
  const Eigen::Vector3d& c = depth.beams_S().front();
  EXPECT_NEAR(c.y() / c.x(), std::tan(43.5 * kDeg) * (1.0 - 1.0 / 640.0), 1e-12);
}

TEST(RangeSensor, A15mmConductorReturnsTheDefaultLidarOutTo50m) {
  const RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kLidar);
  // 2 r >= 0.1 * 3 mrad * d: d <= 0.015 / 0.0003 = 50 m.
  EXPECT_NEAR(p.wireDetectionRange_m(0.0075), 50.0, 1e-9);
  // A thicker one is capped by the lidar's range.
  EXPECT_EQ(p.wireDetectionRange_m(0.5), p.max_range_m);
}

// Each sensor value is checked in the sensor's options, once: the range its meaning gives.
TEST(RangeSensor, EachSensorValueOutOfItsRangeIsRefusedByName) {
  using uavsim::testing::validating;
  const RangeSensorParams lidar = rangeSensorDefaults(RangeSensorType::kLidar);
  const GpsParams camera = visualPositionFix();
  const uavsim::testing::RefusalCase cases[] = {
      // A beam that never returns is no sensor; the footprint is a small-angle cone's.
      {validating(lidar, [](auto& p) { p.dropout = 1.0; }), "dropout"},
      {validating(lidar, [](auto& p) { p.dropout = 0.999; }), ""},
      {validating(lidar, [](auto& p) { p.beam_divergence_rad = 0.51; }), "beam_divergence_rad"},
      {validating(lidar, [](auto& p) { p.beam_divergence_rad = 0.0; }), ""},
      {validating(lidar, [](auto& p) { p.min_return_fraction = 0.0; }), "min_return_fraction"},
      {validating(lidar, [](auto& p) { p.min_return_fraction = 1.01; }), "min_return_fraction"},
      {validating(lidar, [](auto& p) { p.min_return_fraction = 1.0; }), ""},
      {validating(lidar, [](auto& p) { p.max_range_m = p.min_range_m; }), "max_range_m"},
      {validating(lidar, [](auto& p) { p.max_range_m = 1.5e4; }), "max_range_m"},
      {validating(lidar, [](auto& p) { p.max_range_m = RangeSensorParams::kMaxRange_m; }), ""},
      // The EKF fuses a fix at most 1 s late; an outage lasts at least the fix that starts it.
      {validating(camera, [](auto& p) { p.latency_s = 1.01; }), "latency_s"},
      {validating(camera, [](auto& p) { p.latency_s = GpsParams::kMaxLatency_s; }), ""},
      {validating(camera, [](auto& p) { p.dropout_probability = 1.0; }), "dropout_probability"},
      {validating(camera, [](auto& p) { p.dropout_mean_fixes = 0.99; }), "dropout_mean_fixes"},
      {validating(camera, [](auto& p) { p.dropout_mean_fixes = 1e7; }), ""},
      // An obstacle sensor of range 0 sees nothing.
      {validating(ObstacleSensorParams{}, [](auto& p) { p.range_m = 0.0; }), "range_m"},
      {validating(ObstacleSensorParams{}, [](auto& p) { p.range_m = 1e-3; }), ""},
  };
  uavsim::testing::expectRefusals(cases);
}

TEST(RangeSensor, RejectsParametersOutOfRange) {
  RangeSensorParams p;
  p.max_range_m = 0.1;  // below min range
  EXPECT_THROW(RangeSensor(p, 1), std::invalid_argument);
  p = RangeSensorParams{};
  p.vertical_beams = 0;
  EXPECT_THROW(RangeSensor(p, 1), std::invalid_argument);
}

}  // namespace range_sensor_test
}  // namespace uavsim::sim
