#pragma once

#include <Eigen/Core>

#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {

// The four rotors' speed dynamics. A thrust command T_k (N) maps to a commanded speed
// w_cmd = sqrt(T_k / kf) clamped to [w_min, w_max] (the speeds of min_ and max_rotor_thrust_N);
// the speed follows it as a first-order lag, spin-up time constant motor_tau_up_s and
// spin-down motor_tau_down_s (an ESC without active braking decelerates more slowly). The lag
// is discretised exactly for a command held over the step:
//   w <- w + (w_cmd - w) (1 - exp(-dt / tau)),  tau = tau_up if w_cmd > w else tau_down.
// Speeds are magnitudes (rad/s, >= 0); the spin direction of rotor k is in VehicleParams.
class MotorModel {
 public:
  // Starts at the lowest speed. Throws std::invalid_argument for a non-positive dt_s, kf or
  // time constant, a negative km, or thrust limits outside 0 <= min < max.
  MotorModel(const VehicleParams& params, double dt_s);

  // Advances every rotor by dt_s towards the speed for thrust_cmd_N (negative commands mean
  // w_min; a NaN command propagates to the speed so that the caller's divergence check sees it).
  void step(const Eigen::Vector4d& thrust_cmd_N);

  // Sets the speeds directly (e.g. to the hover speed at the start of a flight). Throws
  // std::invalid_argument for a speed outside [w_min, w_max].
  void reset(const Eigen::Vector4d& speed_radps);
  void reset(double speed_radps) { reset(Eigen::Vector4d::Constant(speed_radps)); }

  // The speed a thrust command asks for, after clamping.
  Eigen::Vector4d commandedSpeed_radps(const Eigen::Vector4d& thrust_cmd_N) const;

  // Lowers the top speed below the rated one (a sagging battery voltage): w_max = min(rated,
  // max(w_min, speed)). The speeds above it are not touched until the next step.
  void setMaxSpeed_radps(double speed_radps);

  const Eigen::Vector4d& speed_radps() const { return speed_radps_; }
  // Each rotor's mean angular acceleration over the last step, (w_n+1 - w_n) / dt; 0 before it
  // and after reset.
  const Eigen::Vector4d& acceleration_radps2() const { return accel_radps2_; }
  Eigen::Vector4d thrust_N() const { return kf_ * speed_radps_.array().square(); }
  // Aerodynamic drag torque magnitude of each rotor, km w^2 (N m), opposing its spin.
  Eigen::Vector4d dragTorque_Nm() const { return km_ * speed_radps_.array().square(); }
  // Mechanical power the motors deliver against rotor drag, sum_k km w_k^3 (W).
  double mechanicalPower_W() const { return km_ * speed_radps_.array().cube().sum(); }

  // Speed at which four equal rotors carry the vehicle's weight: sqrt(m g / 4 / kf).
  double hoverSpeed_radps() const { return hover_speed_radps_; }
  double minSpeed_radps() const { return min_speed_radps_; }
  double maxSpeed_radps() const { return max_speed_radps_; }
  double ratedMaxSpeed_radps() const { return rated_max_speed_radps_; }
  double dt_s() const { return dt_s_; }

 private:
  double kf_;
  double km_;
  double dt_s_;
  double min_speed_radps_;
  double max_speed_radps_;
  double rated_max_speed_radps_;
  double hover_speed_radps_;
  double alpha_up_;    // 1 - exp(-dt / tau_up), precomputed: exp is the costliest part of a step
  double alpha_down_;  // 1 - exp(-dt / tau_down)
  Eigen::Vector4d speed_radps_;
  Eigen::Vector4d accel_radps2_ = Eigen::Vector4d::Zero();
};

// The torque on the body of four rotors of inertia J about z_B (spin_k = +1 counter-clockwise
// seen from +z_B): the rotor's angular momentum is h_k = spin_k J w_k e_z, so the motors'
// reaction to its change and the gyroscopic moment of the spinning rotors are
//   tau_B = -sum_k spin_k J wdot_k e_z - omega_B x (sum_k spin_k J w_k) e_z.
Eigen::Vector3d rotorInertiaTorque_B(double inertia_kgm2, const Eigen::Vector4d& spin,
                                     const Eigen::Vector4d& speed_radps,
                                     const Eigen::Vector4d& accel_radps2,
                                     const Eigen::Vector3d& omega_B);

}  // namespace uavsim::sim
