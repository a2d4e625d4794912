#pragma once

#include <Eigen/Core>
#include <cmath>

#include "control/vehicle_config.h"

namespace uavsim::control {

// The controller's estimate of what the rotors give while they follow its commands: each
// rotor's speed lags the speed of its command, w_cmd = sqrt(clamp(T_cmd, min, max) / kf), as
// a first-order system (motor_tau_up_s spinning up, motor_tau_down_s down), discretised
// exactly for a command held over the step:
//   w <- w + (w_cmd - w) (1 - exp(-dt / tau)).
// The disturbance observer compares the measured motion with the thrust this gives, and
// INDI takes its increments from it (Smeur, Chu and de Croon 2016).
class ActuatorModel {
 public:
  explicit ActuatorModel(const VehicleConfig& vehicle);

  // Every rotor at the speed of thrust_N.
  void reset(const Eigen::Vector4d& thrust_N);
  // dt_s > 0 seconds with the commands held.
  void step(const Eigen::Vector4d& thrust_cmd_N, double dt_s);

  const Eigen::Vector4d& speed_radps() const { return speed_radps_; }
  Eigen::Vector4d thrust_N() const { return kf_ * speed_radps_.array().square(); }
  // The speed four equal rotors would need for the same collective, sqrt(mean w^2).
  double meanSpeed_radps() const { return std::sqrt(speed_radps_.squaredNorm() / 4.0); }

 private:
  double kf_;
  double min_speed_radps_;
  double max_speed_radps_;
  double tau_up_s_;
  double tau_down_s_;
  double dt_s_ = 0.0;  // of the cached factors
  double alpha_up_ = 0.0;
  double alpha_down_ = 0.0;
  Eigen::Vector4d speed_radps_;
};

}  // namespace uavsim::control
