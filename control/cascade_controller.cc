#include "control/cascade_controller.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "control/aero_model.h"
#include "control/flat_feedforward.h"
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
         std::isfinite(r.yaw_rad) && std::isfinite(r.yaw_rate_radps) && r.j_W.allFinite() &&
         r.s_W.allFinite();
}

}  // namespace

CascadeController::CascadeController(const CascadeGains& gains, const VehicleConfig& vehicle)
    : gains_(validated(gains)),
      tilt_limit_(gains_.max_tilt_rad),
      vehicle_(validated(vehicle)),
      mixer_(vehicle_.arm_length_m, vehicle_.km_over_kf_m, vehicle_.min_rotor_thrust_N,
             vehicle_.max_rotor_thrust_N),
      position_pid_(makePids(gains_.position)),
      descent_pid_(makePids(gains_.final_descent.value_or(gains_.position))),
      attitude_pid_(makePids(gains_.attitude)),
      rate_pid_(makePids(gains_.rate)),
      actuators_(vehicle_),
      observer_(vehicle_, gains_.terms.observer),
      last_command_N_(Eigen::Vector4d::Constant(vehicle_.hoverThrust_N() / 4.0)) {}

Eigen::Vector3d CascadeController::disturbance_W_N() const {
  return gains_.terms.disturbance_observer ? observer_.force_W_N() : Eigen::Vector3d::Zero();
}

Eigen::Vector3d CascadeController::wind_W() const {
  return gains_.terms.disturbance_observer ? observer_.wind_W() : known_wind_W_;
}

void CascadeController::observe(const VehicleState& estimate, double dt_s) {
  if (!gains_.terms.disturbance_observer) return;
  actuators_.step(last_command_N_, dt_s);
  const Eigen::Vector4d wrench = mixer_.allocation() * actuators_.thrust_N();
  observer_.update(estimate, wrench[0], wrench.tail<3>(), actuators_.meanSpeed_radps(), dt_s);
}

IntegralBound CascadeController::budget(int axis) const {
  IntegralBound b;
  if (!gains_.terms.budget_anti_windup) return b;
  // What the thrust can add to the acceleration beside what the disturbance estimate already
  // takes: horizontally g tan(max_tilt), vertically up to the full thrust and down to the
  // least the thrust vector keeps.
  const double g = vehicle_.gravity_mps2;
  const double used = -disturbance_W_N()[axis] / vehicle_.mass_kg;
  double up, down;
  if (axis < 2) {
    up = down = g * tilt_limit_.tan();
  } else {
    up = 4.0 * vehicle_.max_rotor_thrust_N / vehicle_.mass_kg - g;
    down = (1.0 - kMinVerticalThrustFraction) * g;
  }
  b.upper = std::max(0.0, up - used);
  b.lower = std::min(0.0, -down - used);
  b.hold = axis < 2 ? last_tilt_limited_ : last_thrust_limited_;
  return b;
}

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
  observe(estimate, dt_s);
  // Position loop: acceleration from the error, damped by the velocity error.
  for (int i = 0; i < 3; ++i) {
    Pid& pid = final_descent_ ? descent_pid_[i] : position_pid_[i];
    out.a_W_des[i] = pid.updateWithRate(ref.p_W[i], estimate.p_W[i], ref.v_W[i], estimate.v_W[i],
                                        dt_s, budget(i)) +
                     ref.a_W[i];
  }
  attitudeAndRate(estimate, ref, dt_s, out);
  return out;
}

ControlOutput CascadeController::updateAcceleration(const VehicleState& estimate,
                                                    const Eigen::Vector3d& a_W_des,
                                                    const ReferencePoint& ref, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("CascadeController::updateAcceleration dt_s is " +
                                std::to_string(dt_s) + "; pass a time step > 0 seconds");
  }
  ControlOutput out;
  if (!allFinite(estimate, ref) || !a_W_des.allFinite() || estimate.q_WB.norm() < 1e-6) {
    out.input_fault = true;
    out.rotor_thrust_N.setConstant(vehicle_.min_rotor_thrust_N);
    return out;
  }
  observe(estimate, dt_s);
  out.a_W_des = a_W_des;
  attitudeAndRate(estimate, ref, dt_s, out);
  return out;
}

void CascadeController::attitudeAndRate(const VehicleState& estimate, const ReferencePoint& ref,
                                        double dt_s, ControlOutput& out) {
  const ModelTerms& terms = gains_.terms;
  const double m = vehicle_.mass_kg;
  const double g = vehicle_.gravity_mps2;
  const Eigen::Quaterniond q_WB = estimate.q_WB.normalized();
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  // Bit for bit, so that -0 and +0 keep the signs of their sines.
  if (std::bit_cast<std::uint64_t>(ref.yaw_rad) != std::bit_cast<std::uint64_t>(heading_.yaw_rad)) {
    heading_ = Heading(ref.yaw_rad);
  }
  // The force wanted of rotors and air together, then the rotor thrust vector that gives it
  // with the modelled air force at the attitude it sets, within the tilt and thrust limits.
  Eigen::Vector3d F_W = m * (out.a_W_des + Eigen::Vector3d(0.0, 0.0, g));
  if (terms.disturbance_observer) F_W -= observer_.force_W_N();
  const double min_vertical_N = kMinVerticalThrustFraction * m * g;
  const double max_norm_N = 4.0 * vehicle_.max_rotor_thrust_N;
  const Eigen::Vector3d v_air_W = ref.v_W - wind_W();
  Eigen::Matrix3d R_WD;
  if (terms.drag_feedforward) {
    const RotorThrust t = solveRotorThrust(vehicle_, F_W, v_air_W, heading_, tilt_limit_,
                                           min_vertical_N, max_norm_N, last_aero_force_W_N_);
    last_aero_force_W_N_ = t.R_WD * t.aero.force_B;
    out.thrust_W_N = t.thrust_W_N;
    out.tilt_limited = t.limited;
    out.aero_force_W_N = t.R_WD * t.aero.force_B;
    R_WD = t.R_WD;
  } else {
    const LimitedThrust limited = limitThrust(F_W, tilt_limit_, min_vertical_N, max_norm_N);
    out.thrust_W_N = limited.thrust_W_N;
    out.tilt_limited = limited.limited;
    R_WD = attitudeFromThrust(out.thrust_W_N, heading_);
  }
  const Eigen::Vector3d& t_W = out.thrust_W_N;
  last_tilt_limited_ = t_W.head<2>().norm() >= (1.0 - 1e-9) * t_W.z() * tilt_limit_.tan();
  last_thrust_limited_ =
      t_W.z() <= (1.0 + 1e-9) * min_vertical_N || t_W.norm() >= (1.0 - 1e-9) * max_norm_N;
  out.q_WB_des = Eigen::Quaterniond(R_WD);
  // Only the part along the present body axis helps; the rest would push sideways.
  out.collective_N = std::max(0.0, t_W.dot(R_WB.col(2)));

  // The reference's body rates and angular acceleration: those of R_WD as the thrust vector
  // moves with the reference's jerk and snap (its drag changing with the acceleration).
  if (terms.rate_feedforward) {
    Eigen::Matrix3d J_W = Eigen::Matrix3d::Zero();
    if (terms.drag_feedforward) {
      J_W = R_WD *
            aeroForceJacobian_B(vehicle_, R_WD.transpose() * v_air_W,
                                rotorSpeed_radps(vehicle_, t_W.norm())) *
            R_WD.transpose();
    }
    const Eigen::Vector3d t_dot_W = m * ref.j_W - J_W * ref.a_W;
    const Eigen::Vector3d t_ddot_W = m * ref.s_W - J_W * ref.j_W;
    const FlatRates flat = flatRates(R_WD, t_W, t_dot_W, t_ddot_W, heading_, ref.yaw_rate_radps);
    const Eigen::Matrix3d R_BD = R_WB.transpose() * R_WD;
    out.omega_B_ff = R_BD * flat.omega_D;
    out.alpha_B_ff = R_BD * flat.alpha_D;
  } else {
    out.omega_B_ff = R_WB.transpose().col(2) * ref.yaw_rate_radps;
  }

  // Attitude loop: body rates from the rotation error, plus the feedforward.
  const Eigen::Vector3d error_B = attitudeError_B(q_WB, out.q_WB_des);
  const Eigen::Vector3d& omega_ff_B = out.omega_B_ff;
  for (int i = 0; i < 3; ++i) {
    out.omega_B_des[i] =
        attitude_pid_[i].updateWithRate(error_B[i], 0.0, omega_ff_B[i], estimate.omega_B[i], dt_s) +
        omega_ff_B[i];
  }
  // The air's moment on the vehicle as it is now, at the reference's airspeed.
  if (terms.drag_feedforward) {
    const Eigen::Vector3d v_air_B = R_WB.transpose() * v_air_W;
    const double w = rotorSpeed_radps(vehicle_, out.collective_N);
    out.aero_moment_B_Nm = aeroWrench_B(vehicle_, v_air_B, w, estimate.omega_B).moment_B;
    moment_scale_ = 1.0 / differentialThrustEffectiveness(vehicle_, v_air_B.z(), w);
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
  observe(estimate, dt_s);
  out.collective_N = std::clamp(collective_N, 0.0, 4.0 * vehicle_.max_rotor_thrust_N);
  out.omega_B_des = omega_B_des;
  rateLoop(estimate, dt_s, out);
  return out;
}

void CascadeController::rateLoop(const VehicleState& estimate, double dt_s, ControlOutput& out) {
  // Angular acceleration from the rate error, then the moment that produces it.
  for (int i = 0; i < 3; ++i) {
    out.alpha_B_des[i] =
        rate_pid_[i].update(out.omega_B_des[i], estimate.omega_B[i], dt_s) + out.alpha_B_ff[i];
  }
  const Eigen::Vector3d J_omega = vehicle_.inertia_diag_kgm2.cwiseProduct(estimate.omega_B);
  out.moment_B_Nm = vehicle_.inertia_diag_kgm2.cwiseProduct(out.alpha_B_des) +
                    estimate.omega_B.cross(J_omega) - out.aero_moment_B_Nm;
  if (gains_.terms.disturbance_observer) out.moment_B_Nm -= observer_.moment_B_Nm();
  out.moment_B_Nm.head<2>() *= moment_scale_;

  const MixerOutput mixed = mixer_.mix(out.collective_N, out.moment_B_Nm);
  out.rotor_thrust_N = mixed.rotor_thrust_N;
  out.mixer_saturated = mixed.saturated;
  out.saturated = out.tilt_limited || out.mixer_saturated;
  last_command_N_ = out.rotor_thrust_N;
}

void CascadeController::setFinalDescent(bool final_descent) {
  if (final_descent == final_descent_) return;
  for (int i = 0; i < 3; ++i) {
    if (final_descent) {
      descent_pid_[i].takeIntegralFrom(position_pid_[i]);
    } else {
      position_pid_[i].takeIntegralFrom(descent_pid_[i]);
    }
  }
  final_descent_ = final_descent;
}

void CascadeController::reset() {
  for (auto* loop : {&position_pid_, &descent_pid_, &attitude_pid_, &rate_pid_}) {
    for (Pid& pid : *loop) pid.reset();
  }
  final_descent_ = false;
  observer_.reset();
  actuators_ = ActuatorModel(vehicle_);
  last_command_N_.setConstant(vehicle_.hoverThrust_N() / 4.0);
  last_tilt_limited_ = last_thrust_limited_ = false;
  last_aero_force_W_N_.setZero();
  moment_scale_ = 1.0;
}

}  // namespace uavsim::control
