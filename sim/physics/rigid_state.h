#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/gravity.h"

namespace uavsim::sim {

// The world's gravity is -kStandardGravity_mps2 along z_W.
using control::kStandardGravity_mps2;

// Kinematic state of one rigid body. World frame W is ENU (x east, y north, z up); body
// frame B is FLU (x forward, y left, z up) with its origin at the centre of mass.
struct RigidState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // position of the centre of mass
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // its velocity
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // rotates B vectors into W
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();         // angular velocity of B in W, B axes
};

}  // namespace uavsim::sim
