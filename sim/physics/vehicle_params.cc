#include "sim/physics/vehicle_params.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "control/gravity.h"

namespace uavsim::sim {
namespace {

// Every number's source, and the arithmetic of the derived ones: docs/vehicle.md "Presets".

// RotorPy's hummingbird_params.py (shared/external/rotorpy, the AscTec Hummingbird), number for
// number, so the peer check replays it at identical parameters; what RotorPy does not model is
// marked.
VehicleParams hummingbird() {
  VehicleParams v;
  v.preset = "hummingbird";
  v.mass_kg = 0.500;
  v.arm_length_m = 0.17;
  v.inertia_diag_kgm2 = {3.65e-3, 3.68e-3, 7.03e-3};
  v.kf_N_per_radps2 = 5.57e-06;                       // k_eta
  v.km_Nm_per_radps2 = 1.36e-07;                      // k_m
  v.motor_tau_up_s = v.motor_tau_down_s = 0.005;      // tau_m
  v.max_rotor_thrust_N = 5.57e-06 * 1500.0 * 1500.0;  // rotor_speed_max 1500 rad/s
  v.min_rotor_thrust_N = 0.0;                         // rotor_speed_min 0
  v.drag_N_per_mps2 = {0.5e-2, 0.5e-2, 1e-2};         // c_Dx, c_Dy, c_Dz
  v.rotor_radius_m = 0.10;
  v.rotor_inertia_kgm2 = 0.0;                    // RotorPy has none
  v.aero.rotor_drag_kg_per_rad = 1.19e-04;       // k_d
  v.aero.induced_inflow_kg_per_rad = 2.32e-04;   // k_z
  v.aero.translational_lift_kg_per_m = 3.39e-3;  // k_h
  v.aero.flapping_kgm_per_rad = 0.0;             // k_flap
  // Not in RotorPy: arm plus rotor radius, rounded up; the avionics and the pack chosen.
  v.collision_radius_m = 0.27;
  v.avionics_power_W = 5.0;
  BatteryParams b;  // 3S 2100 mAh, AscTec's stock pack
  b.cells = 3;
  b.capacity_Ah = 2.1;
  b.rated_current_A = 2.1;
  b.internal_resistance_ohm = 0.03;
  v.battery = b;
  return v;
}

// The Crazyflie 2.0 after Foerster (2015, "System Identification of the Crazyflie 2.0 Nano
// Quadrocopter", ETH Zurich) and Bitcraze's published data.
VehicleParams crazyflie() {
  VehicleParams v;
  v.preset = "crazyflie";
  v.mass_kg = 0.027;
  v.arm_length_m = 0.046;  // 92 mm motor to motor across the diagonal
  v.inertia_diag_kgm2 = {16.571710e-6, 16.655602e-6, 29.261652e-6};  // Foerster, diagonal
  // Foerster's kF = 3.16e-10 N/rpm^2, in (rad/s)^2; the drag torque from his torque-to-thrust
  // ratio 0.005964552 m.
  constexpr double kRpmPerRadps = 30.0 / std::numbers::pi;
  v.kf_N_per_radps2 = 3.16e-10 * kRpmPerRadps * kRpmPerRadps;
  v.km_Nm_per_radps2 = 0.005964552 * v.kf_N_per_radps2;
  v.motor_tau_up_s = v.motor_tau_down_s = 0.02;  // chosen, not measured
  v.max_rotor_thrust_N = 0.1597;                 // Foerster's PWM-to-thrust fit at full PWM (65535)
  v.min_rotor_thrust_N = 0.0;
  // The f450's body drag scaled by the frontal area, (0.046 / 0.225)^2: chosen, not measured.
  const double area_ratio = (0.046 / 0.225) * (0.046 / 0.225);
  v.drag_N_per_mps2 = Eigen::Vector3d{0.10, 0.10, 0.15} * area_ratio;
  v.rotor_radius_m = 0.0231348;   // 45 mm propellers (gym-pybullet-drones' cf2x prop_radius)
  v.rotor_inertia_kgm2 = 5.1e-8;  // a 0.3 g, 45 mm propeller as a rod: chosen, not measured
  // Foerster's K_aero, the force per (sum of rotor speeds x body velocity): per rotor, k_d in
  // the rotor plane and k_z along the axis; the other two terms were not identified.
  v.aero.rotor_drag_kg_per_rad = 9.1785e-7;
  v.aero.induced_inflow_kg_per_rad = 10.311e-7;
  v.aero.translational_lift_kg_per_m = 0.0;
  v.aero.flapping_kgm_per_rad = 0.0;
  v.collision_radius_m = 0.07;  // arm plus rotor radius, 0.069 m, rounded up
  v.avionics_power_W = 0.96;    // Bitcraze: 0.24 A at 4.01 V with the motors off
  BatteryParams b;              // Bitcraze's stock 1S 240 mAh pack
  b.cells = 1;
  b.capacity_Ah = 0.240;
  b.rated_current_A = 0.240;
  b.internal_resistance_ohm = 0.1;  // chosen, not measured
  b.cutoff_cell_V = 3.0;            // chosen
  // Bitcraze's thrust stand gives 7.38 W at 27 g of thrust; less the avionics, the motors draw
  // 6.42 W for the 2.39 W of shaft power kf and km give at hover: 0.373 = 0.95 x 0.39.
  b.motor_efficiency = 0.39;
  b.esc_efficiency = 0.95;
  v.battery = b;
  return v;
}

// PX4's Gazebo x500 (PX4-gazebo-models, models/x500 and models/x500_base).
VehicleParams x500() {
  VehicleParams v;
  v.preset = "x500";
  constexpr double kRotorMass_kg = 0.016076923076923075;
  v.mass_kg = 2.0 + 4.0 * kRotorMass_kg;         // base_link plus the four rotor links
  v.arm_length_m = 0.174 * std::numbers::sqrt2;  // rotors at (+-0.174, +-0.174)
  // base_link's (0.021667, 0.021667, 0.04) plus the rotor links, about the centre of mass
  // (docs/vehicle.md gives the sum).
  v.inertia_diag_kgm2 = {0.02389, 0.02389, 0.04400};
  v.kf_N_per_radps2 = 8.54858e-06;                       // motorConstant
  v.km_Nm_per_radps2 = 0.016 * 8.54858e-06;              // momentConstant x motorConstant
  v.motor_tau_up_s = 0.0125;                             // timeConstantUp
  v.motor_tau_down_s = 0.025;                            // timeConstantDown
  v.max_rotor_thrust_N = 8.54858e-06 * 1000.0 * 1000.0;  // maxRotVelocity 1000 rad/s
  v.min_rotor_thrust_N = 0.0;
  // The model has no body drag: the f450's scaled by (arm / 0.225)^2, chosen, not measured.
  const double area_ratio = (v.arm_length_m / 0.225) * (v.arm_length_m / 0.225);
  v.drag_N_per_mps2 = Eigen::Vector3d{0.10, 0.10, 0.15} * area_ratio;
  v.rotor_radius_m = 0.2792307692307692 / 2.0;   // the rotor's collision box, as simulated
  v.rotor_inertia_kgm2 = 2.649858234714004e-05;  // the rotor link's izz
  v.aero.rotor_drag_kg_per_rad = 8.06428e-05;    // rotorDragCoefficient
  // The model has no inflow or lift term; its rolling moment acts along the airspeed, not
  // across it as flapping does, and is left out.
  v.aero.induced_inflow_kg_per_rad = 0.0;
  v.aero.translational_lift_kg_per_m = 0.0;
  v.aero.flapping_kgm_per_rad = 0.0;
  v.collision_radius_m = 0.39;  // arm 0.246 m plus rotor radius 0.140 m, rounded up
  v.avionics_power_W = 10.0;    // chosen, not measured
  v.battery = BatteryParams{};  // the f450's 4S 5000 mAh pack: chosen, the class's common size
  return v;
}

}  // namespace

double VehicleParams::maxRotorSpeed_radps() const {
  return std::sqrt(max_rotor_thrust_N / kf_N_per_radps2);
}

double VehicleParams::minRotorSpeed_radps() const {
  return std::sqrt(min_rotor_thrust_N / kf_N_per_radps2);
}

const std::vector<std::string>& vehiclePresetNames() {
  static const std::vector<std::string> names{"f450", "hummingbird", "crazyflie", "x500"};
  return names;
}

VehicleParams vehiclePreset(const std::string& name) {
  if (name == "f450") return VehicleParams{};
  if (name == "hummingbird") return hummingbird();
  if (name == "crazyflie") return crazyflie();
  if (name == "x500") return x500();
  std::string list;
  for (const std::string& n : vehiclePresetNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown vehicle preset '" + name + "' (expected: " + list +
                              ", or a preset file ending in .yaml)");
}

control::VehicleConfig controlConfig(const VehicleParams& v) {
  control::VehicleConfig c;
  c.mass_kg = v.mass_kg;
  c.inertia_diag_kgm2 = v.inertia_diag_kgm2;
  c.gravity_mps2 = control::kStandardGravity_mps2;
  c.arm_length_m = v.arm_length_m;
  c.km_over_kf_m = v.kmOverKf_m();
  c.min_rotor_thrust_N = v.min_rotor_thrust_N;
  c.max_rotor_thrust_N = v.max_rotor_thrust_N;
  c.kf_N_per_radps2 = v.kf_N_per_radps2;
  c.body_drag_N_per_mps2 = v.drag_N_per_mps2;
  const bool rotor_aero = v.aero.model == AeroModel::kFull;
  c.rotor_drag_kg_per_rad = rotor_aero ? v.aero.rotor_drag_kg_per_rad : 0.0;
  c.induced_inflow_kg_per_rad = rotor_aero ? v.aero.induced_inflow_kg_per_rad : 0.0;
  c.translational_lift_kg_per_m = rotor_aero ? v.aero.translational_lift_kg_per_m : 0.0;
  c.flapping_kgm_per_rad = rotor_aero ? v.aero.flapping_kgm_per_rad : 0.0;
  c.motor_tau_up_s = v.motor_tau_up_s;
  c.motor_tau_down_s = v.motor_tau_down_s;
  return c;
}

}  // namespace uavsim::sim
