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

  // Throws std::invalid_argument, naming the field and the fix, unless every value is
  // finite, mass, inertia, gravity, arm and km/kf are > 0, and
  // 0 <= min_rotor_thrust_N < max_rotor_thrust_N with 4 min < m g < 4 max (it must be
  // able to hover).
  void validate() const;

  double hoverThrust_N() const { return mass_kg * gravity_mps2; }
};

}  // namespace uavsim::control
