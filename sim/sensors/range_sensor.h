#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/base/normal_stream.h"

namespace uavsim::sim {

enum class RangeSensorType { kLidar, kDepth };

// disturbances.sensors.range: a spinning lidar or a depth camera (docs/sensing.md). The sensor
// frame S has x forward (the depth camera's optical axis, the lidar's azimuth 0), y left, z up;
// it sits on the body at X_BS = (mount_xyz, mount_rpy). Defaults: rangeSensorDefaults(type).
struct RangeSensorParams {
  RangeSensorType type = RangeSensorType::kLidar;
  double horizontal_fov_deg = 360.0;
  double vertical_fov_deg = 30.0;
  int horizontal_beams = 180;  // lidar: azimuth steps per scan; depth: image columns
  int vertical_beams = 16;     // lidar: rings; depth: image rows
  double min_range_m = 0.3;    // nearer returns are discarded (the sensor's blind zone)
  double max_range_m = 100.0;
  double rate_hz = 10.0;              // scans (lidar) or frames (depth) per second
  double sigma_m = 0.03;              // range noise, Gaussian, on every return
  double dropout = 0.0;               // probability that a beam returns nothing at all
  double beam_divergence_rad = 3e-3;  // full angle of a beam's cone
  // A thin object (a conductor) returns a beam when it covers at least this fraction of the
  // beam's footprint diameter at its range (docs/sensing.md, "thin wires").
  double min_return_fraction = 0.1;
  // The online map inserts one ray per distinct end cell (OctoMap's discretised insertion)
  // instead of one per beam; the presets' default (docs/mapping.md).
  bool discretize = false;
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d mount_rpy_deg = Eigen::Vector3d::Zero();

  int beamCount() const { return horizontal_beams * vertical_beams; }
  Eigen::Isometry3d X_BS() const;
  // The footprint radius of a beam at range_m (a cone of full angle beam_divergence_rad).
  double footprintRadius_m(double range_m) const { return 0.5 * beam_divergence_rad * range_m; }
  // The farthest range at which a conductor of radius wire_radius_m still returns a beam: where
  // its diameter is min_return_fraction of the footprint's, capped at max_range_m.
  double wireDetectionRange_m(double wire_radius_m) const;
};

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
  // Throws std::invalid_argument for parameters out of their ranges (the loader checks them
  // first with located messages).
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
