#pragma once

#include <Eigen/Core>

namespace uavsim::control {

// Gains and limits of one loop of the cascade, per axis (x, y, z for position;
// roll, pitch, yaw for attitude and rate).
struct LoopGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();
  Eigen::Vector3d ki = Eigen::Vector3d::Zero();
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();
  // Anti-windup: the integral term (ki * integral) is clamped to +-integral_limit.
  Eigen::Vector3d integral_limit = Eigen::Vector3d::Constant(1e9);
  // The loop's output (PID sum) is clamped to +-output_limit.
  Eigen::Vector3d output_limit = Eigen::Vector3d::Constant(1e9);
  // Cut-off of the first-order filter on the derivative term, Hz.
  double derivative_cutoff_hz = 50.0;
};

// The whole cascade: position -> attitude -> angular rate -> mixer.
// Units: position loop output is an acceleration (m/s^2); attitude loop output is a
// body rate (rad/s); rate loop output is an angular acceleration (rad/s^2), which the
// controller multiplies by the inertia to obtain a moment.
struct CascadeGains {
  LoopGains position;
  LoopGains attitude;
  LoopGains rate;
  double max_tilt_rad = 0.6;  // limit on the commanded tilt of the thrust vector
};

}  // namespace uavsim::control
