#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "control/vehicle_config.h"

namespace uavsim::control {

// The controller's estimate of what the rotors give while they follow its commands: each
// rotor's thrust follows its command, clamped to [min, max], as a linear first-order lag of
// the mean of the motors' spin-up and spin-down time constants (a rotor's thrust kf w^2 moves
// with its speed's time constant for small changes), discretised exactly for a command held
// over the step:
//   T <- T + (T_cmd - T) (1 - exp(-dt / tau)),  tau = (motor_tau_up_s + motor_tau_down_s) / 2.
// Linear on purpose: what the real rotors do beyond it (the faster spin-up rectifies a
// jittering command into a little more thrust than its mean) is then part of what the
// disturbance observer estimates, and so compensated. The disturbance observer compares the
// measured motion with the thrust this gives, and INDI takes its increments from it (Smeur,
// Chu and de Croon 2016).
class ActuatorModel {
 public:
  explicit ActuatorModel(const VehicleConfig& vehicle);

  // Every rotor at thrust_N (clamped).
  void reset(const Eigen::Vector4d& thrust_N);
  // dt_s > 0 seconds with the commands held.
  void step(const Eigen::Vector4d& thrust_cmd_N, double dt_s);

  const Eigen::Vector4d& thrust_N() const { return thrust_N_; }
  // The speed of four equal rotors of the same collective, sqrt(sum T / (4 kf)).
  double meanSpeed_radps() const { return std::sqrt(std::max(thrust_N_.sum(), 0.0) / (4.0 * kf_)); }

 private:
  double kf_;
  double min_thrust_N_;
  double max_thrust_N_;
  double tau_s_;
  double dt_s_ = 0.0;  // of the cached factor
  double alpha_ = 0.0;
  Eigen::Vector4d thrust_N_;
};

}  // namespace uavsim::control
