#pragma once

#include <Eigen/Core>

#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {

// What one rotor's aerodynamics in edgewise flow add to its thrust kf w^2 along z_B, in body
// axes: the force acts at the hub, the moment is the flapping moment about it.
struct RotorAeroWrench {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
};

// The terms of RotorAeroParams for a rotor spinning at w_radps (>= 0) whose hub moves through
// the air at v_air_hub_B (body axes; the air velocity seen by the hub is its negative):
//   force_B  = (-k_d w v_x, -k_d w v_y, -k_z w v_z + k_h (v_x^2 + v_y^2))
//   moment_B = -k_flap w (e_z x v) = k_flap w (v_y, -v_x, 0)
// Inline: it runs for each rotor at every physics step, and returned through memory from
// another file its six numbers cost more than computing them.
inline RotorAeroWrench rotorAeroWrench(const RotorAeroParams& aero, double w_radps,
                                       const Eigen::Vector3d& v_air_hub_B) {
  const Eigen::Vector3d& v = v_air_hub_B;
  const double v_perp2 = v.x() * v.x() + v.y() * v.y();
  RotorAeroWrench out;
  out.force_B.x() = -aero.rotor_drag_kg_per_rad * w_radps * v.x();
  out.force_B.y() = -aero.rotor_drag_kg_per_rad * w_radps * v.y();
  out.force_B.z() = -aero.induced_inflow_kg_per_rad * w_radps * v.z() +
                    aero.translational_lift_kg_per_m * v_perp2;
  out.moment_B.x() = aero.flapping_kgm_per_rad * w_radps * v.y();
  out.moment_B.y() = -aero.flapping_kgm_per_rad * w_radps * v.x();
  return out;
}

// The hub's velocity through the air: the body's, R_BW (v_W - wind_W), plus omega_B x r_B.
inline Eigen::Vector3d hubAirVelocity_B(const Eigen::Vector3d& v_air_B,
                                        const Eigen::Vector3d& omega_B,
                                        const Eigen::Vector3d& r_hub_B) {
  return v_air_B + omega_B.cross(r_hub_B);
}

}  // namespace uavsim::sim
