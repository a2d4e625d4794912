#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "control/actuator_model.h"
#include "control/cascade_gains.h"
#include "control/disturbance_observer.h"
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
  Eigen::Vector3d alpha_B_des = Eigen::Vector3d::Zero();  // rate loop + feedforward, rad/s^2
  // The feedforward terms: the body rates and angular acceleration of the reference, and the
  // modelled air force at the reference (world frame) and air moment (body).
  Eigen::Vector3d omega_B_ff = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_B_ff = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_moment_B_Nm = Eigen::Vector3d::Zero();
  bool tilt_limited = false;     // the thrust vector was tilted back or shortened
  bool mixer_saturated = false;  // the rotors could not give the demanded wrench
  bool saturated = false;        // either of the two
  // The estimate or reference was not finite: the controller kept its state, left
  // the loops alone and commands the minimum rotor thrust. The caller reports it.
  bool input_fault = false;
};

// Cascaded PID of section 2 of "Intelligent Landing and Obstacle Avoidance for UAV
// Drones", in the exact thrust-vector form, with the vehicle model's terms of
// gains.terms (docs/control.md):
//   position PID per axis (D from v_ref - v) + a_ref  -> a_des
//   F_W = m (a_des + g z_W) - d_hat                    (d_hat: DisturbanceObserver)
//   t + R(t) F_aero(v_ref - w_hat) = F_W, tilt and thrust limits -> t, collective, R_WD
//   attitude PID on log(R_WB^T R_WD) (D from omega_ff - omega) + omega_ff -> omega_des
//   rate PID (D on the filtered gyro) + alpha_ff       -> alpha_des
//   M = J alpha_des + omega x J omega - M_aero, mixer  -> rotor thrusts
// omega_ff and alpha_ff are the flat outputs' (flatRates) from the reference's jerk and snap.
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
  // ref gives the heading, the velocity of the drag feedforward and the jerk and snap of the
  // rate feedforward; its position and acceleration are not used.
  ControlOutput updateAcceleration(const VehicleState& estimate, const Eigen::Vector3d& a_W_des,
                                   const ReferencePoint& ref, double dt_s);

  // The air's velocity (world frame) the drag feedforward uses while the disturbance observer
  // is off: a wind known from elsewhere. Zero until set.
  void setKnownWind_W(const Eigen::Vector3d& wind_W) { known_wind_W_ = wind_W; }
  // The estimates the feedforward uses: the external force (N, zero without the observer) and
  // the air's velocity (the observer's, or the known wind).
  Eigen::Vector3d disturbance_W_N() const;
  Eigen::Vector3d wind_W() const;
  const DisturbanceObserver& observer() const { return observer_; }
  const ActuatorModel& actuators() const { return actuators_; }

  // Forgets every integral and filter, as before the first update.
  void reset();

  // From now on (true) the position loop flies with gains.final_descent, if the gains have it,
  // until set false; the integral term carries over both ways.
  void setFinalDescent(bool final_descent);

  const CascadeGains& gains() const { return gains_; }
  const VehicleConfig& vehicle() const { return vehicle_; }
  const Mixer& mixer() const { return mixer_; }

 private:
  // The actuator model and the observer over the step that ends now.
  void observe(const VehicleState& estimate, double dt_s);
  void attitudeAndRate(const VehicleState& estimate, const ReferencePoint& ref, double dt_s,
                       ControlOutput& out);
  void rateLoop(const VehicleState& estimate, double dt_s, ControlOutput& out);
  IntegralBound budget(int axis) const;

  CascadeGains gains_;
  TiltLimit tilt_limit_;
  Heading heading_{0.0};  // the last yaw asked for
  VehicleConfig vehicle_;
  Mixer mixer_;
  std::array<Pid, 3> position_pid_;
  std::array<Pid, 3> descent_pid_;  // gains.final_descent (or position)
  bool final_descent_ = false;
  std::array<Pid, 3> attitude_pid_;
  std::array<Pid, 3> rate_pid_;
  ActuatorModel actuators_;
  DisturbanceObserver observer_;
  Eigen::Vector4d last_command_N_;    // what the rotors were told over the step now ending
  bool last_tilt_limited_ = false;    // the horizontal thrust was cut back at the last step
  bool last_thrust_limited_ = false;  // the vertical thrust was at a limit at the last step
  Eigen::Vector3d known_wind_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_aero_force_W_N_ = Eigen::Vector3d::Zero();  // the solve's warm start
  // 1 / differentialThrustEffectiveness at the last attitude step: roll and pitch moments
  // asked of the mixer are scaled by it.
  double moment_scale_ = 1.0;
};

}  // namespace uavsim::control
