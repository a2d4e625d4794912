#pragma once

#include <Eigen/Core>
#include <vector>

#include "planning/speed_profile.h"

namespace uavsim::planning {

// What the controller tracks at one instant, world frame.
struct TrajectorySample {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
};

// A time-parameterised reference r(t), v(t), a(t), yaw(t). Before t = 0 it holds the
// start, after duration_s() the end.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual TrajectorySample sample(double t_s) const = 0;
  virtual double duration_s() const = 0;
  virtual double length_m() const = 0;
};

struct SpeedLimits {
  double max_speed_mps = 3.0;
  double max_accel_mps2 = 2.0;
  double max_jerk_mps3 = 5.0;
};

// Straight segments between waypoints, each flown rest to rest with a
// SmoothSpeedProfile, at a constant yaw.
class PolylineTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument for fewer than one waypoint or invalid limits.
  PolylineTrajectory(std::vector<Eigen::Vector3d> waypoints_W, const SpeedLimits& limits,
                     double yaw_rad);

  TrajectorySample sample(double t_s) const override;
  double duration_s() const override { return start_times_s_.back(); }
  double length_m() const override { return length_m_; }
  const std::vector<Eigen::Vector3d>& waypoints() const { return waypoints_W_; }

 private:
  std::vector<Eigen::Vector3d> waypoints_W_;
  std::vector<SmoothSpeedProfile> profiles_;  // one per segment
  std::vector<double> start_times_s_;         // segment k starts at [k]; back() = end
  double length_m_ = 0.0;
  double yaw_rad_;
};

}  // namespace uavsim::planning
