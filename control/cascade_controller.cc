#include "control/cascade_controller.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "control/thrust_attitude.h"

namespace uavsim::control {
namespace {

// The thrust vector keeps at least this fraction of hover thrust upwards, so it never
// points at or below the horizon (a reference asking to fall faster than g).
constexpr double kMinVerticalThrustFraction = 0.1;

const CascadeGains& validated(const CascadeGains& gains) {
  validate(gains);
  return gains;
}

const VehicleConfig& validated(const VehicleConfig& vehicle) {
  vehicle.validate();
  return vehicle;
}

std::array<Pid, 3> makePids(const LoopGains& loop) {
  return {Pid(axisGains(loop, 0)), Pid(axisGains(loop, 1)), Pid(axisGains(loop, 2))};
}

bool allFinite(const VehicleState& s, const ReferencePoint& r) {
  return s.p_W.allFinite() && s.v_W.allFinite() && s.q_WB.coeffs().allFinite() &&
         s.omega_B.allFinite() && r.p_W.allFinite() && r.v_W.allFinite() && r.a_W.allFinite() &&
         std::isfinite(r.yaw_rad) && std::isfinite(r.yaw_rate_radps);
}

}  // namespace

CascadeController::CascadeController(const CascadeGains& gains, const VehicleConfig& vehicle)
    : gains_(validated(gains)),
      tilt_limit_(gains_.max_tilt_rad),
      vehicle_(validated(vehicle)),
      mixer_(vehicle_.arm_length_m, vehicle_.km_over_kf_m, vehicle_.min_rotor_thrust_N,
             vehicle_.max_rotor_thrust_N),
      position_pid_(makePids(gains_.position)),
      attitude_pid_(makePids(gains_.attitude)),
      rate_pid_(makePids(gains_.rate)) {}

ControlOutput CascadeController::update(const VehicleState& estimate, const ReferencePoint& ref,
                                        double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("CascadeController::update dt_s is " + std::to_string(dt_s) +
                                "; pass the time since the previous update, > 0 seconds");
  }
  ControlOutput out;
  if (!allFinite(estimate, ref) || estimate.q_WB.norm() < 1e-6) {
    out.input_fault = true;
    out.rotor_thrust_N.setConstant(vehicle_.min_rotor_thrust_N);
    return out;
  }
  // Position loop: acceleration from the error, damped by the velocity error.
  for (int i = 0; i < 3; ++i) {
    out.a_W_des[i] = position_pid_[i].updateWithRate(ref.p_W[i], estimate.p_W[i], ref.v_W[i],
                                                     estimate.v_W[i], dt_s) +
                     ref.a_W[i];
  }
  attitudeAndRate(estimate, ref.yaw_rad, ref.yaw_rate_radps, dt_s, out);
  return out;
}

ControlOutput CascadeController::updateAcceleration(const VehicleState& estimate,
                                                    const Eigen::Vector3d& a_W_des, double yaw_rad,
                                                    double yaw_rate_radps, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("CascadeController::updateAcceleration dt_s is " +
                                std::to_string(dt_s) + "; pass a time step > 0 seconds");
  }
  ControlOutput out;
  const ReferencePoint probe{estimate.p_W, estimate.v_W, a_W_des, yaw_rad, yaw_rate_radps};
  if (!allFinite(estimate, probe) || estimate.q_WB.norm() < 1e-6) {
    out.input_fault = true;
    out.rotor_thrust_N.setConstant(vehicle_.min_rotor_thrust_N);
    return out;
  }
  out.a_W_des = a_W_des;
  attitudeAndRate(estimate, yaw_rad, yaw_rate_radps, dt_s, out);
  return out;
}

void CascadeController::attitudeAndRate(const VehicleState& estimate, double yaw_rad,
                                        double yaw_rate_radps, double dt_s, ControlOutput& out) {
  const double m = vehicle_.mass_kg;
  const double g = vehicle_.gravity_mps2;
  const Eigen::Quaterniond q_WB = estimate.q_WB.normalized();
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  // Thrust vector, its limits, and the attitude that points the rotors along it.
  const Eigen::Vector3d F_W = m * (out.a_W_des + Eigen::Vector3d(0.0, 0.0, g));
  const LimitedThrust limited = limitThrust(F_W, tilt_limit_, kMinVerticalThrustFraction * m * g,
                                            4.0 * vehicle_.max_rotor_thrust_N);
  out.thrust_W_N = limited.thrust_W_N;
  out.tilt_limited = limited.limited;
  // Bit for bit, so that -0 and +0 keep the signs of their sines.
  if (std::bit_cast<std::uint64_t>(yaw_rad) != std::bit_cast<std::uint64_t>(heading_.yaw_rad)) {
    heading_ = Heading(yaw_rad);
  }
  const Eigen::Matrix3d R_WD = attitudeFromThrust(out.thrust_W_N, heading_);
  out.q_WB_des = Eigen::Quaterniond(R_WD);
  // Only the part along the present body axis helps; the rest would push sideways.
  out.collective_N = std::max(0.0, out.thrust_W_N.dot(R_WB.col(2)));

  // Attitude loop: body rates from the rotation error, plus the yaw-rate feedforward.
  const Eigen::Vector3d error_B = attitudeError_B(q_WB, out.q_WB_des);
  const Eigen::Vector3d omega_ff_B = R_WB.transpose().col(2) * yaw_rate_radps;
  for (int i = 0; i < 3; ++i) {
    out.omega_B_des[i] =
        attitude_pid_[i].updateWithRate(error_B[i], 0.0, omega_ff_B[i], estimate.omega_B[i], dt_s) +
        omega_ff_B[i];
  }

  rateLoop(estimate, dt_s, out);
}

ControlOutput CascadeController::updateRates(const VehicleState& estimate, double collective_N,
                                             const Eigen::Vector3d& omega_B_des, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("CascadeController::updateRates dt_s is " + std::to_string(dt_s) +
                                "; pass a time step > 0 seconds");
  }
  ControlOutput out;
  if (!estimate.omega_B.allFinite() || !std::isfinite(collective_N) || !omega_B_des.allFinite()) {
    out.input_fault = true;
    out.rotor_thrust_N.setConstant(vehicle_.min_rotor_thrust_N);
    return out;
  }
  out.collective_N = std::clamp(collective_N, 0.0, 4.0 * vehicle_.max_rotor_thrust_N);
  out.omega_B_des = omega_B_des;
  rateLoop(estimate, dt_s, out);
  return out;
}

void CascadeController::rateLoop(const VehicleState& estimate, double dt_s, ControlOutput& out) {
  // Angular acceleration from the rate error, then the moment that produces it.
  for (int i = 0; i < 3; ++i) {
    out.alpha_B_des[i] = rate_pid_[i].update(out.omega_B_des[i], estimate.omega_B[i], dt_s);
  }
  const Eigen::Vector3d J_omega = vehicle_.inertia_diag_kgm2.cwiseProduct(estimate.omega_B);
  out.moment_B_Nm =
      vehicle_.inertia_diag_kgm2.cwiseProduct(out.alpha_B_des) + estimate.omega_B.cross(J_omega);

  const MixerOutput mixed = mixer_.mix(out.collective_N, out.moment_B_Nm);
  out.rotor_thrust_N = mixed.rotor_thrust_N;
  out.mixer_saturated = mixed.saturated;
  out.saturated = out.tilt_limited || out.mixer_saturated;
}

void CascadeController::reset() {
  for (auto* loop : {&position_pid_, &attitude_pid_, &rate_pid_}) {
    for (Pid& pid : *loop) pid.reset();
  }
}

}  // namespace uavsim::control
