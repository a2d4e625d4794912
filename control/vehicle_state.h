#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

namespace uavsim::control {

// The vehicle's state as the controller sees it (an estimate or the truth).
// World frame ENU, body frame FLU.
struct VehicleState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // position, m
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // velocity, m/s
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();         // body rates, rad/s
  // Specific force, what an accelerometer at the centre of mass reads, R_WB^T (a_W + g e_z),
  // m/s^2 (an estimator's: bias removed). NaN: none measured; the disturbance observer then
  // works from the velocity, and INDI refuses to run.
  Eigen::Vector3d f_B = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

}  // namespace uavsim::control
