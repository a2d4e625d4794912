#pragma once

#include <Eigen/Core>

#include "planning/speed_profile.h"
#include "planning/trajectory.h"

namespace uavsim::planning {

// The final descent of a landing: hold `top_W` for `hold_s` (the vehicle settles after the
// approach), then straight down at `descent_speed_mps`, reached and left through jerk-limited
// ramps (SmoothSpeedProfile), to `bottom_z_m`. Put bottom_z_m below the touchdown height so
// that the vehicle reaches the surface at the descent speed, not while slowing to rest.
class DescentTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument for bottom_z_m above top_W.z(), a negative hold or
  // non-positive limits.
  DescentTrajectory(const Eigen::Vector3d& top_W, double bottom_z_m, double hold_s, double yaw_rad,
                    double descent_speed_mps, double max_accel_mps2, double max_jerk_mps3);

  TrajectorySample sample(double t_s) const override;
  double duration_s() const override { return hold_s_ + profile_.duration_s(); }
  double length_m() const override { return profile_.length_m(); }
  // When the vehicle starts to go down, from this trajectory's t = 0.
  double descentStart_s() const { return hold_s_; }

 private:
  Eigen::Vector3d top_W_;
  double hold_s_;
  double yaw_rad_;
  SmoothSpeedProfile profile_;
};

// `first`, then `second` from first.duration_s() on (second's own t = 0 there). Holds
// references: both must outlive it. Meant for a second that starts where the first ends.
class ChainedTrajectory final : public Trajectory {
 public:
  ChainedTrajectory(const Trajectory& first, const Trajectory& second)
      : first_(first), second_(second) {}

  TrajectorySample sample(double t_s) const override;
  double duration_s() const override { return first_.duration_s() + second_.duration_s(); }
  double length_m() const override { return first_.length_m() + second_.length_m(); }

 private:
  const Trajectory& first_;
  const Trajectory& second_;
};

}  // namespace uavsim::planning
