#include "sim/physics/rotor_aero.h"

namespace uavsim::sim {

RotorAeroWrench rotorAeroWrench(const RotorAeroParams& aero, double w_radps,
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

}  // namespace uavsim::sim
