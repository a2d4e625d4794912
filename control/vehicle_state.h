#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace uavsim::control {

// The vehicle's state as the controller sees it (an estimate or the truth).
// World frame ENU, body frame FLU.
struct VehicleState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // position, m
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // velocity, m/s
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();         // body rates, rad/s
};

}  // namespace uavsim::control
