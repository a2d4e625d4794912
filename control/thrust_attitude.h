#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace uavsim::control {

// The thrust vector the limits allow, and whether they changed it.
struct LimitedThrust {
  Eigen::Vector3d thrust_W_N = Eigen::Vector3d::Zero();
  bool limited = false;
};

// Limits a desired thrust vector F_W (world frame ENU, newtons), keeping its vertical
// part first because altitude is what the vehicle must not lose:
//   1. F_z is raised to at least min_vertical_N (> 0), so the thrust never points
//      at or below the horizon and the attitude stays defined;
//   2. the horizontal part is shortened until the tilt from +z_W is <= max_tilt_rad;
//   3. if |F| > max_norm_N, the horizontal part is shortened further, and F_z is
//      capped at max_norm_N only if that is not enough.
// Throws std::invalid_argument unless 0 < max_tilt_rad < pi/2 and
// 0 < min_vertical_N <= max_norm_N.
LimitedThrust limitThrust(const Eigen::Vector3d& thrust_W_N, double max_tilt_rad,
                          double min_vertical_N, double max_norm_N);

// A tilt limit with its tangent, checked and computed once for a caller that limits at every
// step. Throws std::invalid_argument unless 0 < max_tilt_rad < pi/2.
class TiltLimit {
 public:
  explicit TiltLimit(double max_tilt_rad);
  double max_tilt_rad() const { return max_tilt_rad_; }
  double tan() const { return tan_; }

 private:
  double max_tilt_rad_;
  double tan_;
};

// limitThrust with the limit's tangent at hand: the same result.
LimitedThrust limitThrust(const Eigen::Vector3d& thrust_W_N, const TiltLimit& tilt,
                          double min_vertical_N, double max_norm_N);

// The attitude R_WB whose body z axis points along thrust_W (which must have a
// positive z component: throws std::invalid_argument otherwise) and whose z-y-x
// (yaw-pitch-roll) yaw angle is yaw_rad. Built as in Mellinger and Kumar (2011):
//   z_B = F / |F|,  y_C = [-sin(yaw), cos(yaw), 0],
//   x_B = y_C x z_B / |y_C x z_B|,  y_B = z_B x x_B.
// x_B is orthogonal to y_C, so its heading is exactly yaw_rad; |y_C x z_B| >= z_B.z > 0.
Eigen::Matrix3d attitudeFromThrust(const Eigen::Vector3d& thrust_W, double yaw_rad);

// A yaw angle with its sine and cosine, for a caller whose yaw often holds from one step to the
// next (a hover, a straight leg).
struct Heading {
  explicit Heading(double yaw_rad);
  double yaw_rad;
  double sin;
  double cos;
};

// attitudeFromThrust with the yaw's sine and cosine at hand: the same result.
Eigen::Matrix3d attitudeFromThrust(const Eigen::Vector3d& thrust_W, const Heading& heading);

// The rotation vector (unit axis times angle, angle in [0, pi]) that takes the body
// frame B to the desired frame D, expressed in B: log(R_WB^T R_WD). It is exact at
// any angle, and a yaw error comes out wrapped to [-pi, pi]. Both quaternions are
// normalised first.
Eigen::Vector3d attitudeError_B(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_WD);

// The z-y-x yaw angle of R_WB, in [-pi, pi].
double yawOf(const Eigen::Matrix3d& R_WB);

// The angle wrapped to [-pi, pi]: std::remainder(angle, 2 pi). Within [-pi, pi] that is the
// angle itself (the quotient rounds to 0, ties to even), so it is returned as it is: the same
// bits, without the division (the flight's yaw metric wraps at every control step).
inline double wrapAngle(double angle_rad) {
  if (std::abs(angle_rad) <= std::numbers::pi) return angle_rad;
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

}  // namespace uavsim::control
