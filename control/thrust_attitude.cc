#include "control/thrust_attitude.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace uavsim::control {

TiltLimit::TiltLimit(double max_tilt_rad) : max_tilt_rad_(max_tilt_rad) {
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < std::numbers::pi / 2.0)) {
    throw std::invalid_argument("max_tilt_rad is " + std::to_string(max_tilt_rad) +
                                "; it must lie strictly between 0 and pi/2");
  }
  tan_ = std::tan(max_tilt_rad);
}

LimitedThrust limitThrust(const Eigen::Vector3d& thrust_W_N, double max_tilt_rad,
                          double min_vertical_N, double max_norm_N) {
  return limitThrust(thrust_W_N, TiltLimit(max_tilt_rad), min_vertical_N, max_norm_N);
}

LimitedThrust limitThrust(const Eigen::Vector3d& thrust_W_N, const TiltLimit& tilt,
                          double min_vertical_N, double max_norm_N) {
  if (!(min_vertical_N > 0.0 && min_vertical_N <= max_norm_N && std::isfinite(max_norm_N))) {
    throw std::invalid_argument("thrust limits min_vertical_N = " + std::to_string(min_vertical_N) +
                                ", max_norm_N = " + std::to_string(max_norm_N) +
                                "; they need 0 < min_vertical_N <= max_norm_N, finite");
  }
  LimitedThrust out{thrust_W_N, false};
  Eigen::Vector3d& F = out.thrust_W_N;
  if (F.z() < min_vertical_N) {
    F.z() = min_vertical_N;
    out.limited = true;
  }
  double horizontal_N = F.head<2>().norm();
  const double max_horizontal_N = F.z() * tilt.tan();
  if (horizontal_N > max_horizontal_N) {
    F.head<2>() *= max_horizontal_N / horizontal_N;
    horizontal_N = max_horizontal_N;
    out.limited = true;
  }
  if (F.norm() > max_norm_N) {
    out.limited = true;
    if (F.z() >= max_norm_N) {
      F = Eigen::Vector3d(0.0, 0.0, max_norm_N);
    } else {
      // horizontal_N > 0 here, since |F| > max_norm_N > F_z.
      F.head<2>() *= std::sqrt(max_norm_N * max_norm_N - F.z() * F.z()) / horizontal_N;
    }
  }
  return out;
}

Heading::Heading(double yaw) : yaw_rad(yaw), sin(std::sin(yaw)), cos(std::cos(yaw)) {}

Eigen::Matrix3d attitudeFromThrust(const Eigen::Vector3d& thrust_W, double yaw_rad) {
  return attitudeFromThrust(thrust_W, Heading(yaw_rad));
}

Eigen::Matrix3d attitudeFromThrust(const Eigen::Vector3d& thrust_W, const Heading& heading) {
  if (!(thrust_W.z() > 0.0)) {
    throw std::invalid_argument(
        "attitudeFromThrust needs a thrust vector with a positive z component (got z = " +
        std::to_string(thrust_W.z()) + "); limit the tilt first (limitThrust)");
  }
  const Eigen::Vector3d z_B = thrust_W.normalized();
  const Eigen::Vector3d y_C(-heading.sin, heading.cos, 0.0);
  const Eigen::Vector3d x_B = y_C.cross(z_B).normalized();
  const Eigen::Vector3d y_B = z_B.cross(x_B);
  Eigen::Matrix3d R_WB;
  R_WB.col(0) = x_B;
  R_WB.col(1) = y_B;
  R_WB.col(2) = z_B;
  return R_WB;
}

Eigen::Vector3d attitudeError_B(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_WD) {
  Eigen::Quaterniond q_BD = q_WB.normalized().conjugate() * q_WD.normalized();
  if (q_BD.w() < 0.0) q_BD.coeffs() = -q_BD.coeffs();  // the shorter way round
  const Eigen::Vector3d v = q_BD.vec();
  const double s = v.norm();
  // angle = 2 atan2(s, w); near zero angle / s -> 2 / w.
  const double scale = (s > 1e-9) ? 2.0 * std::atan2(s, q_BD.w()) / s : 2.0 / q_BD.w();
  return scale * v;
}

double yawOf(const Eigen::Matrix3d& R_WB) { return std::atan2(R_WB(1, 0), R_WB(0, 0)); }

}  // namespace uavsim::control
