#include "control/actuator_model.h"

#include <algorithm>
#include <cmath>

namespace uavsim::control {

ActuatorModel::ActuatorModel(const VehicleConfig& v)
    : kf_(v.kf_N_per_radps2),
      min_thrust_N_(v.min_rotor_thrust_N),
      max_thrust_N_(v.max_rotor_thrust_N),
      tau_s_(0.5 * (v.motor_tau_up_s + v.motor_tau_down_s)) {
  reset(Eigen::Vector4d::Constant(v.hoverThrust_N() / 4.0));
}

void ActuatorModel::reset(const Eigen::Vector4d& thrust_N) {
  thrust_N_ = thrust_N.cwiseMax(min_thrust_N_).cwiseMin(max_thrust_N_);
}

void ActuatorModel::step(const Eigen::Vector4d& thrust_cmd_N, double dt_s) {
  if (dt_s != dt_s_) {  // the control step rarely changes: exp once
    dt_s_ = dt_s;
    alpha_ = 1.0 - std::exp(-dt_s / tau_s_);
  }
  thrust_N_ += alpha_ * (thrust_cmd_N.cwiseMax(min_thrust_N_).cwiseMin(max_thrust_N_) - thrust_N_);
}

}  // namespace uavsim::control
