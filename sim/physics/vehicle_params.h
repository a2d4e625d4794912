#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "control/vehicle_config.h"

namespace uavsim::sim {

// Physical description of a quadcopter in X configuration. Body frame FLU
// (x forward, y left, z up). Rotor k (k = 0..3) sits at azimuth 45 + 90 k degrees
// (front-left, rear-left, rear-right, front-right), `arm_length_m` from the centre.
// Rotors 0 and 2 spin counter-clockwise seen from above (+z_B), 1 and 3 clockwise;
// a rotor's drag torque on the body is opposite to its spin: -spin * km * w^2 about z_B.
// Which aerodynamics act on the vehicle. kBodyDragOnly is the model before rotor aerodynamics
// and rotor inertia were added: quadratic body drag only (bit for bit the old outputs).
enum class AeroModel { kFull, kBodyDragOnly };

// Rotor aerodynamics in edgewise flow, per rotor, from the air velocity v at its hub in body
// axes (v = R_BW (v_W - wind_W) + omega_B x r_k), v_perp = (v_x, v_y, 0). The standard forms
// (Faessler et al. 2018, Svacha et al. 2020, RotorPy's Multirotor) with w the rotor speed:
//   rotor drag (H-force)   F_H = -k_d w v_perp
//   induced inflow          dT = -k_z w v_z
//   translational lift      dT = +k_h |v_perp|^2
//   blade flapping          M  = -k_flap w (e_z x v)  (the disc tilts away from the wind)
// A coefficient of 0 switches its term off. Values and sources: docs/vehicle.md.
struct RotorAeroParams {
  AeroModel model = AeroModel::kFull;
  double rotor_drag_kg_per_rad = 2.44e-4;        // k_d, N / (rad/s * m/s)
  double induced_inflow_kg_per_rad = 4.75e-4;    // k_z, N / (rad/s * m/s)
  double translational_lift_kg_per_m = 5.47e-3;  // k_h, N / (m/s)^2
  double flapping_kgm_per_rad = 7.3e-6;          // k_flap, N m / (rad/s * m/s)
};

// A lithium-polymer pack after Tremblay and Dessaint (2009), fitted to three points of its
// discharge curve at rated_current_A (docs/vehicle.md): per cell, full_cell_V at no charge
// drawn, exp_cell_V at the end of the exponential zone, nominal_cell_V at the end of the
// nominal zone.
struct BatteryParams {
  int cells = 4;             // in series
  double capacity_Ah = 5.0;  // rated charge Q
  double full_cell_V = 4.2;
  double exp_cell_V = 3.95;
  double exp_capacity_fraction = 0.05;  // of Q, at exp_cell_V
  double nominal_cell_V = 3.7;
  double nominal_capacity_fraction = 0.8;  // of Q, at nominal_cell_V
  double rated_current_A = 5.0;            // 1 C: the current of the three points
  double internal_resistance_ohm = 0.02;   // the whole pack
  double cutoff_cell_V = 3.3;              // under load; below it the flight ends ("battery")
  double motor_efficiency = 0.80;          // shaft power / electrical power into the motor
  double esc_efficiency = 0.95;            // power into the motor / power drawn from the pack
};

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
  // Propeller plus motor bell about the spin axis; its reaction and gyroscopic torques act on
  // the body (kFull only).
  double rotor_inertia_kgm2 = 6.4e-5;
  RotorAeroParams aero;
  // none: an unlimited supply at the rated voltage (the model before the battery).
  std::optional<BatteryParams> battery = BatteryParams{};

  double maxRotorSpeed_radps() const;
  double minRotorSpeed_radps() const;
  double kmOverKf_m() const { return km_Nm_per_radps2 / kf_N_per_radps2; }
};

// The named presets (docs/vehicle.md "Presets" gives every number's source); throws
// std::invalid_argument for an unknown name.
VehicleParams vehiclePreset(const std::string& name);
const std::vector<std::string>& vehiclePresetNames();

// What the controller is told of the vehicle (control/ does not depend on sim/).
control::VehicleConfig controlConfig(const VehicleParams& vehicle);

}  // namespace uavsim::sim
