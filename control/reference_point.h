#pragma once

#include <Eigen/Core>

namespace uavsim::control {

// One sample of the reference trajectory: where the vehicle should be, and the
// derivatives the controller feeds forward. World frame ENU.
struct ReferencePoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // m/s^2
  double yaw_rad = 0.0;                           // heading, z-y-x yaw; any value (wrapped)
  double yaw_rate_radps = 0.0;                    // about z_W
  // Jerk and snap, for the body-rate and angular-acceleration feedforward (0: none known).
  Eigen::Vector3d j_W = Eigen::Vector3d::Zero();  // m/s^3
  Eigen::Vector3d s_W = Eigen::Vector3d::Zero();  // m/s^4
};

}  // namespace uavsim::control
