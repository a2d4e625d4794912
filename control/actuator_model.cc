#include "control/actuator_model.h"

#include <algorithm>
#include <cmath>

namespace uavsim::control {

ActuatorModel::ActuatorModel(const VehicleConfig& v)
    : kf_(v.kf_N_per_radps2),
      min_speed_radps_(std::sqrt(v.min_rotor_thrust_N / v.kf_N_per_radps2)),
      max_speed_radps_(std::sqrt(v.max_rotor_thrust_N / v.kf_N_per_radps2)),
      tau_up_s_(v.motor_tau_up_s),
      tau_down_s_(v.motor_tau_down_s) {
  reset(Eigen::Vector4d::Constant(v.hoverThrust_N() / 4.0));
}

void ActuatorModel::reset(const Eigen::Vector4d& thrust_N) {
  for (int k = 0; k < 4; ++k) {
    speed_radps_[k] =
        std::clamp(std::sqrt(std::max(thrust_N[k], 0.0) / kf_), min_speed_radps_, max_speed_radps_);
  }
}

void ActuatorModel::step(const Eigen::Vector4d& thrust_cmd_N, double dt_s) {
  if (dt_s != dt_s_) {  // the control step rarely changes: exp once
    dt_s_ = dt_s;
    alpha_up_ = 1.0 - std::exp(-dt_s / tau_up_s_);
    alpha_down_ = 1.0 - std::exp(-dt_s / tau_down_s_);
  }
  for (int k = 0; k < 4; ++k) {
    const double w_cmd = std::clamp(std::sqrt(std::max(thrust_cmd_N[k], 0.0) / kf_),
                                    min_speed_radps_, max_speed_radps_);
    double& w = speed_radps_[k];
    w += (w_cmd - w) * (w_cmd > w ? alpha_up_ : alpha_down_);
  }
}

}  // namespace uavsim::control
