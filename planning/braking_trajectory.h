#pragma once

#include <Eigen/Core>

#include "planning/trajectory.h"

namespace uavsim::planning {

// `path` from its time t0_s on, slowed to a stop along its own curve: with x = t / brake_s, the
// path's clock runs at the rate sigma'(x) = 1 - 3x^2 + 2x^3, which falls from 1 to 0 with zero
// slope at both ends. So position, velocity and acceleration equal the path's at t = 0
// (sigma' = 1, sigma'' = 0), and at t = brake_s the reference is at rest with zero
// acceleration at the path's point of time t0 + brake_s / 2; then it holds there. The
// deceleration is v sigma'' <= 1.5 v / brake_s and the jerk about 6 v / brake_s^2 (v the
// path's speed). Keeps a reference to `path`, which must outlive it.
class BrakingTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument for brake_s <= 0 or a non-finite time.
  BrakingTrajectory(const Trajectory& path, double t0_s, double brake_s);

  // The shortest brake_s whose deceleration and jerk keep within `limits` for the path's
  // speeds over the stretch the braking covers (at least kMinBrake_s).
  static double brakeDuration_s(const Trajectory& path, double t0_s, const SpeedLimits& limits);
  static constexpr double kMinBrake_s = 0.1;

  TrajectorySample sample(double t_s) const override;
  double duration_s() const override { return brake_s_; }
  double length_m() const override { return length_m_; }
  // Where it comes to rest.
  const Eigen::Vector3d& stop_W() const { return stop_W_; }

 private:
  const Trajectory& path_;
  double t0_s_;
  double brake_s_;
  double length_m_ = 0.0;
  Eigen::Vector3d stop_W_;
};

}  // namespace uavsim::planning
