#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/base/normal_stream.h"
#include "sim/sensors/range_sensor_options.h"

namespace uavsim::sim {

// The defaults of a sensor of `type` (what `type:` alone gives):
// - lidar: 360 x 30 deg, 16 rings x 180 azimuth steps (2 deg) = 2880 beams, 10 Hz, 0.3-100 m,
//   sigma 3 cm, 3 mrad divergence: a VLP-16's field, rings, range, noise and divergence with its
//   azimuth thinned from 0.2 to 2 deg, so a scan costs about a millisecond;
// - depth: 87 x 58 deg, 64 x 48 pixels (a D435's field binned down), 30 Hz, 0.3-10 m, sigma 2 cm;
//   its divergence is one binned pixel's angle (87 deg / 64 = 23.7 mrad).
RangeSensorParams rangeSensorDefaults(RangeSensorType type);

// disturbances.sensors.range.preset: a sensor at its real density, for realism over speed
// (docs/mapping.md gives the cost of each):
// - vlp16 (a lidar): the defaults' Velodyne VLP-16 at its 0.2 deg azimuth step, 16 x 1800 =
//   28,800 beams a scan at 10 Hz (288,000 beams a second);
// - d435 (a depth camera): the defaults' RealSense D435 at its 640 x 480 pixels, 30 Hz, its
//   divergence one pixel's angle (87 deg / 640 = 2.37 mrad).
// Both insert their scans discretised (discretize): many of their beams end in the same cell.
enum class RangeSensorPreset { kVlp16, kD435 };
RangeSensorType presetType(RangeSensorPreset preset);
RangeSensorParams rangeSensorPreset(RangeSensorPreset preset);

// What one beam measured.
struct RangeReturn {
  enum class Kind {
    kHit,      // range_m is a measured range (noise included)
    kNoHit,    // nothing within max range: free space up to it
    kDropout,  // no return at all: nothing learnt
  };
  Kind kind = Kind::kNoHit;
  double range_m = 0.0;
};

// The sensor's beams and its measurement model; the casting is the caller's (RayCaster).
// Every beam of every scan draws a uniform (dropout) and a normal deviate (noise) from the
// sensor's own stream ("range"), in beam order, whatever it hits, so the noise of one beam does
// not depend on the world.
class RangeSensor {
 public:
  // Throws InvalidValue unless params.validate() passes (the loader calls it first and locates
  // the refusal at the key).
  RangeSensor(const RangeSensorParams& params, std::uint64_t seed);

  const RangeSensorParams& params() const { return params_; }
  // Unit directions of the beams in S: lidar ring by ring (lowest first), azimuth from
  // -fov/2 anticlockwise; depth row by row (top first), columns left to right.
  const std::vector<Eigen::Vector3d>& beams_S() const { return beams_S_; }
  const Eigen::Isometry3d& X_BS() const { return X_BS_; }

  // The measured returns of one scan from the true ranges of its beams (+inf: no surface
  // within max range); true ranges below min range count as no return (dropout).
  void measure(const std::vector<double>& true_range_m, std::vector<RangeReturn>& out);

 private:
  RangeSensorParams params_;
  Eigen::Isometry3d X_BS_;
  std::vector<Eigen::Vector3d> beams_S_;
  NormalStream noise_;
};

}  // namespace uavsim::sim
