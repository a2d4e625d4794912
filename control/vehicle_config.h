#pragma once

#include <Eigen/Core>

#include "control/gravity.h"

namespace uavsim::control {

// What the controller needs to know of the vehicle, so control does not depend on
// sim/. The defaults are the f450 preset of sim/vehicle_params.h; the simulator fills
// every field from its VehicleParams.
struct VehicleConfig {
  double mass_kg = 2.5;
  Eigen::Vector3d inertia_diag_kgm2{0.0152, 0.0152, 0.0270};  // body axes FLU
  double gravity_mps2 = kStandardGravity_mps2;
  double arm_length_m = 0.225;
  double km_over_kf_m = 2.0e-7 / 1.25e-5;  // rotor drag torque per newton of thrust
  double min_rotor_thrust_N = 0.0;
  double max_rotor_thrust_N = 15.0;

  // The controller's model of the aerodynamics (control/aero_model.h, docs/control.md "The
  // drag model"): the rotor terms of sim/physics/rotor_aero.h summed over four rotors at one
  // speed, and the body's quadratic drag. Zero switches a term off; the simulator gives the
  // true vehicle's values unless a study of model mismatch gives others.
  double kf_N_per_radps2 = 1.25e-5;  // rotor thrust kf w^2: the rotor speed of a thrust
  Eigen::Vector3d body_drag_N_per_mps2{0.10, 0.10, 0.15};  // F_B = -c .* |v_air| v_air_B
  double rotor_drag_kg_per_rad = 2.44e-4;                  // k_d, H-force per rotor
  double induced_inflow_kg_per_rad = 4.75e-4;              // k_z
  double translational_lift_kg_per_m = 5.47e-3;            // k_h
  double flapping_kgm_per_rad = 7.3e-6;                    // k_flap
  // First-order rotor speed lags: the controller's estimate of the thrust the rotors give
  // while they follow a command (the disturbance observer's and INDI's actuator model).
  double motor_tau_up_s = 0.03;
  double motor_tau_down_s = 0.05;

  // Throws std::invalid_argument, naming the field and the fix, unless every value is
  // finite, mass, inertia, gravity, arm, km/kf, kf and the motor time constants are > 0, the
  // aerodynamic coefficients >= 0, and 0 <= min_rotor_thrust_N < max_rotor_thrust_N with
  // 4 min < m g < 4 max (it must be able to hover).
  void validate() const;

  double hoverThrust_N() const { return mass_kg * gravity_mps2; }
  // The steepest climb the rotors allow, level: 4 max_rotor_thrust / m - g.
  double maxClimbAcceleration_mps2() const {
    return 4.0 * max_rotor_thrust_N / mass_kg - gravity_mps2;
  }
};

}  // namespace uavsim::control
