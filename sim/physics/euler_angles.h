#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace uavsim::sim {

// Roll, pitch, yaw (z-y-x) of R_WB.
inline Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

// The yaw of rollPitchYaw alone (the same arithmetic, without the other two angles' trigonometry).
inline double yawOf(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

// An angle wrapped to [-pi, pi]. Within it the remainder is the angle itself (the quotient rounds
// to 0, ties to even), so it is returned as it is: the same bits, without the division.
inline double wrapAngle(double a_rad) {
  if (std::abs(a_rad) <= std::numbers::pi) return a_rad;
  return std::remainder(a_rad, 2.0 * std::numbers::pi);
}

}  // namespace uavsim::sim
