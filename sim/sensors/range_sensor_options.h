#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace uavsim::sim {

enum class RangeSensorType { kLidar, kDepth };

// disturbances.sensors.range: a spinning lidar or a depth camera (docs/sensing.md). The sensor
// frame S has x forward (the depth camera's optical axis, the lidar's azimuth 0), y left, z up;
// it sits on the body at X_BS = (mount_xyz, mount_rpy). Defaults: rangeSensorDefaults(type).
struct RangeSensorParams {
  // Beyond any range sensor's reach (long-range lidars see about 2 km).
  static constexpr double kMaxRange_m = 1e4;
  // A beam's footprint is the small-angle cone's (footprintRadius_m): within about 2 % up to this.
  static constexpr double kMaxBeamDivergence_rad = 0.5;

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

  // Throws InvalidValue (core/require.h) naming the first field out of its range: beams >= 1;
  // the fields of view in (0, 360] (lidar) or (0, 180) (depth) horizontally and (0, 180] or
  // (0, 180) vertically; min_range_m >= 0 and max_range_m in (min_range_m, kMaxRange_m];
  // rate_hz > 0, sigma_m >= 0; dropout in [0, 1) (at 1 no beam returns: no sensor);
  // beam_divergence_rad in [0, kMaxBeamDivergence_rad]; min_return_fraction in (0, 1] (of the
  // footprint's diameter). range_sensor.cc.
  void validate() const;
};

}  // namespace uavsim::sim
