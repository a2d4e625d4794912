#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "control/vehicle_config.h"

namespace uavsim::control {

// The aerodynamic force and moment the controller expects on the vehicle, body axes.
struct AeroWrench {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
};

// The controller's drag model (docs/control.md "The drag model"): the rotor terms of
// sim/physics/rotor_aero.h for four rotors at one speed w, and the body's quadratic drag. For
// v = v_air_B, the vehicle's velocity relative to the air in body axes, and the body rates
// omega_B:
//   F_x = -(4 k_d w + c_x |v|) v_x,   F_y = -(4 k_d w + c_y |v|) v_y,
//   F_z = -(4 k_z w + c_z |v|) v_z + 4 k_h (v_x^2 + v_y^2),
//   M   = 4 k_flap w (v_y, -v_x, 0) - w L^2 (2 k_z omega_x, 2 k_z omega_y, 4 k_d omega_z).
// The last term is what the rotation adds at the hubs (omega x r_k): induced inflow against
// roll and pitch, the H-forces against yaw. What it leaves out is second order in the spread
// of the rotor speeds.
AeroWrench aeroWrench_B(const VehicleConfig& vehicle, const Eigen::Vector3d& v_air_B,
                        double rotor_speed_radps, const Eigen::Vector3d& omega_B);

// d force_B / d v_air_B of aeroWrench_B at the same point (N per m/s).
Eigen::Matrix3d aeroForceJacobian_B(const VehicleConfig& vehicle, const Eigen::Vector3d& v_air_B,
                                    double rotor_speed_radps);

// The part of a differential rotor thrust command that reaches the body. The mixer's thrusts
// are kf w^2; a rotor sped up by dw gives 2 kf w dw more of it but k_z v_z dw less induced-
// inflow thrust, so a roll or pitch moment asked of the mixer arrives scaled by
//   eta = 1 - k_z v_z / (2 kf w),   v_z = v_air_B.z (0.87 holding still in 10 m/s of wind).
// Clamped to [0.25, 4] (w near 0).
inline double differentialThrustEffectiveness(const VehicleConfig& vehicle, double v_air_z_B,
                                              double rotor_speed_radps) {
  const double w = std::max(rotor_speed_radps, 1e-9);
  const double eta =
      1.0 - vehicle.induced_inflow_kg_per_rad * v_air_z_B / (2.0 * vehicle.kf_N_per_radps2 * w);
  return std::clamp(eta, 0.25, 4.0);
}

// The speed of four equal rotors that give collective_N together: sqrt(max(T, 0) / (4 kf)).
inline double rotorSpeed_radps(const VehicleConfig& vehicle, double collective_N) {
  return collective_N > 0.0 ? std::sqrt(collective_N / (4.0 * vehicle.kf_N_per_radps2)) : 0.0;
}

}  // namespace uavsim::control
