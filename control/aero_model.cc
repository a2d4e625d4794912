#include "control/aero_model.h"

#include <cmath>

namespace uavsim::control {

AeroWrench aeroWrench_B(const VehicleConfig& c, const Eigen::Vector3d& v, double rotor_speed_radps,
                        const Eigen::Vector3d& omega_B) {
  const double w = rotor_speed_radps;
  const double speed = v.norm();
  const double h_force = 4.0 * c.rotor_drag_kg_per_rad * w;
  const double inflow = 4.0 * c.induced_inflow_kg_per_rad * w;
  AeroWrench out;
  out.force_B.x() = -(h_force + c.body_drag_N_per_mps2.x() * speed) * v.x();
  out.force_B.y() = -(h_force + c.body_drag_N_per_mps2.y() * speed) * v.y();
  out.force_B.z() = -(inflow + c.body_drag_N_per_mps2.z() * speed) * v.z() +
                    4.0 * c.translational_lift_kg_per_m * (v.x() * v.x() + v.y() * v.y());
  const double flap = 4.0 * c.flapping_kgm_per_rad * w;
  const double L2w = c.arm_length_m * c.arm_length_m * w;
  out.moment_B.x() = flap * v.y() - 2.0 * c.induced_inflow_kg_per_rad * L2w * omega_B.x();
  out.moment_B.y() = -flap * v.x() - 2.0 * c.induced_inflow_kg_per_rad * L2w * omega_B.y();
  out.moment_B.z() = -4.0 * c.rotor_drag_kg_per_rad * L2w * omega_B.z();
  return out;
}

Eigen::Matrix3d aeroForceJacobian_B(const VehicleConfig& c, const Eigen::Vector3d& v,
                                    double rotor_speed_radps) {
  const double w = rotor_speed_radps;
  const double speed = v.norm();
  // d(|v| v_i)/dv_j = |v| delta_ij + v_i v_j / |v|; at rest the quadratic drag has no slope.
  const Eigen::Vector3d unit = speed > 1e-12 ? Eigen::Vector3d(v / speed) : Eigen::Vector3d::Zero();
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) {
    J.row(i) = -c.body_drag_N_per_mps2[i] * v[i] * unit.transpose();
    J(i, i) -= c.body_drag_N_per_mps2[i] * speed;
  }
  J(0, 0) -= 4.0 * c.rotor_drag_kg_per_rad * w;
  J(1, 1) -= 4.0 * c.rotor_drag_kg_per_rad * w;
  J(2, 2) -= 4.0 * c.induced_inflow_kg_per_rad * w;
  J(2, 0) += 8.0 * c.translational_lift_kg_per_m * v.x();
  J(2, 1) += 8.0 * c.translational_lift_kg_per_m * v.y();
  return J;
}

}  // namespace uavsim::control
