#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "control/cascade_gains.h"
#include "control/mixer.h"
#include "control/pid.h"
#include "control/reference_point.h"
#include "control/thrust_attitude.h"
#include "control/vehicle_config.h"
#include "control/vehicle_state.h"

namespace uavsim::control {

// One step's commands and the set-points of the inner loops.
struct ControlOutput {
  Eigen::Vector4d rotor_thrust_N = Eigen::Vector4d::Zero();  // to the motors, rotor order
  // What the controller asked of the mixer. The rotor thrusts realise exactly this
  // unless mixer_saturated.
  double collective_N = 0.0;
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W_des = Eigen::Vector3d::Zero();     // position loop + feedforward
  Eigen::Vector3d thrust_W_N = Eigen::Vector3d::Zero();  // after the tilt and thrust limits
  Eigen::Quaterniond q_WB_des = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_B_des = Eigen::Vector3d::Zero();  // attitude loop + feedforward
  Eigen::Vector3d alpha_B_des = Eigen::Vector3d::Zero();  // rate loop, rad/s^2
  bool tilt_limited = false;     // the thrust vector was tilted back or shortened
  bool mixer_saturated = false;  // the rotors could not give the demanded wrench
  bool saturated = false;        // either of the two
  // The estimate or reference was not finite: the controller kept its state, left
  // the loops alone and commands the minimum rotor thrust. The caller reports it.
  bool input_fault = false;
};

// Cascaded PID of section 2 of "Intelligent Landing and Obstacle Avoidance for UAV
// Drones", in the exact thrust-vector form (docs/control.md):
//   position PID per axis (D from v_ref - v) + a_ref  -> a_des
//   F_W = m (a_des + g z_W), tilt and thrust limits   -> collective, R_WD
//   attitude PID on log(R_WB^T R_WD) (D from omega_ff - omega) + omega_ff -> omega_des
//   rate PID (D on the filtered gyro)                  -> alpha_des
//   M = J alpha_des + omega x J omega, mixer           -> rotor thrusts
// No heap allocation and no virtual call per step.
class CascadeController {
 public:
  // Throws std::invalid_argument for invalid gains (validate(CascadeGains)) or vehicle
  // (VehicleConfig::validate()).
  CascadeController(const CascadeGains& gains, const VehicleConfig& vehicle);

  // One control step, dt_s > 0 seconds after the previous one (throws
  // std::invalid_argument otherwise).
  ControlOutput update(const VehicleState& estimate, const ReferencePoint& ref, double dt_s);

  // The inner loops alone, for a controller of the caller's that commands a collective thrust
  // (N, along z_B) and body rates: rate PID, moment, mixer. The outer loops keep their state.
  // A non-finite input gives input_fault, as update() does.
  ControlOutput updateRates(const VehicleState& estimate, double collective_N,
                            const Eigen::Vector3d& omega_B_des, double dt_s);

  // The loops below the position loop, for a controller of the caller's that commands an
  // acceleration a_W_des (m/s^2, world frame, gravity excluded) and a heading: thrust vector and
  // its limits, attitude, rate, mixer. The position loop keeps its state. A non-finite input
  // gives input_fault, as update() does.
  ControlOutput updateAcceleration(const VehicleState& estimate, const Eigen::Vector3d& a_W_des,
                                   double yaw_rad, double yaw_rate_radps, double dt_s);

  // Forgets every integral and filter, as before the first update.
  void reset();

  const CascadeGains& gains() const { return gains_; }
  const VehicleConfig& vehicle() const { return vehicle_; }
  const Mixer& mixer() const { return mixer_; }

 private:
  void attitudeAndRate(const VehicleState& estimate, double yaw_rad, double yaw_rate_radps,
                       double dt_s, ControlOutput& out);
  void rateLoop(const VehicleState& estimate, double dt_s, ControlOutput& out);

  CascadeGains gains_;
  TiltLimit tilt_limit_;
  Heading heading_{0.0};  // the last yaw asked for
  VehicleConfig vehicle_;
  Mixer mixer_;
  std::array<Pid, 3> position_pid_;
  std::array<Pid, 3> attitude_pid_;
  std::array<Pid, 3> rate_pid_;
};

}  // namespace uavsim::control
