#include "control/flat_feedforward.h"

#include <algorithm>
#include <cmath>

namespace uavsim::control {
namespace {

constexpr int kMaxIterations = 12;
constexpr double kTolerance = 1e-9;  // of m g

}  // namespace

RotorThrust solveRotorThrust(const VehicleConfig& vehicle, const Eigen::Vector3d& force_W_N,
                             const Eigen::Vector3d& v_air_W, const Heading& heading,
                             const TiltLimit& tilt, double min_vertical_N, double max_norm_N,
                             const Eigen::Vector3d& aero_guess_W_N) {
  RotorThrust out;
  // g(t) = limit(force - R(t) F_aero(t)); its fixed point is the thrust.
  const auto g = [&](const Eigen::Vector3d& t) {
    out.R_WD = attitudeFromThrust(t, heading);
    out.aero = aeroWrench_B(vehicle, out.R_WD.transpose() * v_air_W,
                            rotorSpeed_radps(vehicle, t.norm()), Eigen::Vector3d::Zero());
    return limitThrust(force_W_N - out.R_WD * out.aero.force_B, tilt, min_vertical_N, max_norm_N);
  };
  const double tolerance_N = kTolerance * vehicle.hoverThrust_N();
  LimitedThrust x = limitThrust(force_W_N - aero_guess_W_N, tilt, min_vertical_N, max_norm_N);
  LimitedThrust gx = g(x.thrust_W_N);
  Eigen::Vector3d f = gx.thrust_W_N - x.thrust_W_N;
  Eigen::Vector3d t = gx.thrust_W_N;
  bool limited = gx.limited;
  for (int i = 1; i < kMaxIterations && f.norm() >= tolerance_N; ++i) {
    const LimitedThrust gn = g(t);
    const Eigen::Vector3d fn = gn.thrust_W_N - t;
    // Anderson's acceleration of depth 1 (a secant step) where no limit bends the map.
    const Eigen::Vector3d df = fn - f;
    const double df2 = df.squaredNorm();
    const double gamma = (!gn.limited && !gx.limited && df2 > 0.0) ? df.dot(fn) / df2 : 0.0;
    const Eigen::Vector3d next = gn.thrust_W_N - gamma * (gn.thrust_W_N - gx.thrust_W_N);
    f = fn;
    gx = gn;
    limited = gn.limited;
    t = gamma == 0.0 ? gn.thrust_W_N : next;
    if (fn.norm() < tolerance_N) {
      t = gn.thrust_W_N;
      break;
    }
  }
  // The last iterate of g is within its limits; an accelerated one might not be.
  const LimitedThrust final_t = limitThrust(t, tilt, min_vertical_N, max_norm_N);
  out.thrust_W_N = final_t.thrust_W_N;
  out.limited = limited || final_t.limited;
  out.R_WD = attitudeFromThrust(out.thrust_W_N, heading);
  return out;
}

FlatRates flatRates(const Eigen::Matrix3d& R_WD, const Eigen::Vector3d& thrust_W,
                    const Eigen::Vector3d& thrust_dot_W, const Eigen::Vector3d& thrust_ddot_W,
                    const Heading& heading, double yaw_rate) {
  const Eigen::Vector3d x_D = R_WD.col(0);
  const Eigen::Vector3d y_D = R_WD.col(1);
  const Eigen::Vector3d z_D = R_WD.col(2);
  const double n = thrust_W.norm();
  const double n_dot = z_D.dot(thrust_dot_W);
  const Eigen::Vector3d z_dot = (thrust_dot_W - z_D * n_dot) / n;
  const double n_ddot = z_dot.dot(thrust_dot_W) + z_D.dot(thrust_ddot_W);
  const Eigen::Vector3d z_ddot = (thrust_ddot_W - 2.0 * z_dot * n_dot - z_D * n_ddot) / n;

  const Eigen::Vector3d x_C(heading.cos, heading.sin, 0.0);
  const Eigen::Vector3d y_C(-heading.sin, heading.cos, 0.0);
  const double yc_z = y_C.dot(z_D);
  const double s = std::sqrt(std::max(1.0 - yc_z * yc_z, 1e-12));  // |y_C x z_D| >= z_D.z > 0

  FlatRates out;
  Eigen::Vector3d& w = out.omega_D;
  w.x() = -y_D.dot(z_dot);
  w.y() = x_D.dot(z_dot);
  w.z() = (yaw_rate * x_C.dot(x_D) + w.y() * yc_z) / s;

  Eigen::Vector3d& a = out.alpha_D;
  a.x() = w.z() * w.y() - y_D.dot(z_ddot);
  a.y() = -w.x() * w.z() + x_D.dot(z_ddot);
  // omega_z = N / s: differentiate both with x_C' = psi' y_C, y_C' = -psi' x_C,
  // x_D' = omega_z y_D - omega_y z_D.
  const Eigen::Vector3d x_D_dot = w.z() * y_D - w.y() * z_D;
  const double yc_z_dot = -yaw_rate * x_C.dot(z_D) + y_C.dot(z_dot);
  const double N_dot =
      yaw_rate * (yaw_rate * y_C.dot(x_D) + x_C.dot(x_D_dot)) + a.y() * yc_z + w.y() * yc_z_dot;
  const double s_dot = -yc_z * yc_z_dot / s;
  a.z() = (N_dot - w.z() * s_dot) / s;
  return out;
}

}  // namespace uavsim::control
