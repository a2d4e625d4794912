#pragma once

#include <Eigen/Core>
#include <string>

namespace uavsim::sim {

// Physical description of a quadcopter in X configuration. Body frame FLU
// (x forward, y left, z up). Rotor k (k = 0..3) sits at azimuth 45 + 90 k degrees
// (front-left, rear-left, rear-right, front-right), `arm_length_m` from the centre.
// Rotors 0 and 2 spin counter-clockwise seen from above (+z_B), 1 and 3 clockwise;
// a rotor's drag torque on the body is opposite to its spin: -spin * km * w^2 about z_B.
struct VehicleParams {
  std::string preset = "f450";
  double mass_kg = 2.5;
  double arm_length_m = 0.225;
  Eigen::Vector3d inertia_diag_kgm2{0.0152, 0.0152, 0.0270};  // docs/vehicle.md
  double kf_N_per_radps2 = 1.25e-5;                           // thrust T = kf w^2
  double km_Nm_per_radps2 = 2.0e-7;                           // drag torque Q = km w^2
  double motor_tau_up_s = 0.03;      // first-order rotor speed lag, spinning up
  double motor_tau_down_s = 0.05;    // ... and spinning down (ESC with active braking)
  double max_rotor_thrust_N = 15.0;  // sets the top rotor speed sqrt(max / kf)
  double min_rotor_thrust_N = 0.0;   // idle; sets the lowest rotor speed
  // Quadratic body drag F_B = -drag .* |v_air_B| .* v_air_B, N/(m/s)^2, body axes.
  Eigen::Vector3d drag_N_per_mps2{0.10, 0.10, 0.15};
  double collision_radius_m = 0.36;  // sphere enclosing frame and propeller tips (0.352 m)
  double avionics_power_W = 15.0;    // constant electrical load in the energy metric
  double rotor_radius_m = 0.127;     // 10-inch propellers; sets the ground effect (0: none)

  double maxRotorSpeed_radps() const;
  double minRotorSpeed_radps() const;
  double kmOverKf_m() const { return km_Nm_per_radps2 / kf_N_per_radps2; }
};

// The named presets; throws std::invalid_argument for an unknown name.
VehicleParams vehiclePreset(const std::string& name);

}  // namespace uavsim::sim
