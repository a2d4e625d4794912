#include "control/vehicle_config.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace uavsim::control {
namespace {

void requirePositive(double value, const std::string& name, const char* unit) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument("vehicle config " + name + " is " + std::to_string(value) +
                                "; it must be a finite number > 0 " + unit);
  }
}

void requireNonNegative(double value, const std::string& name, const char* unit) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw std::invalid_argument("vehicle config " + name + " is " + std::to_string(value) +
                                "; it must be a finite number >= 0 " + unit +
                                " (0 switches the term off)");
  }
}

}  // namespace

void VehicleConfig::validate() const {
  requirePositive(mass_kg, "mass_kg", "kg");
  for (int i = 0; i < 3; ++i) {
    requirePositive(inertia_diag_kgm2[i], "inertia_diag_kgm2[" + std::to_string(i) + "]", "kg m^2");
  }
  requirePositive(gravity_mps2, "gravity_mps2", "m/s^2");
  requirePositive(arm_length_m, "arm_length_m", "m");
  requirePositive(km_over_kf_m, "km_over_kf_m", "m (km / kf)");
  requirePositive(kf_N_per_radps2, "kf_N_per_radps2", "N / (rad/s)^2");
  requirePositive(motor_tau_up_s, "motor_tau_up_s", "s");
  requirePositive(motor_tau_down_s, "motor_tau_down_s", "s");
  for (int i = 0; i < 3; ++i) {
    requireNonNegative(body_drag_N_per_mps2[i], "body_drag_N_per_mps2[" + std::to_string(i) + "]",
                       "N/(m/s)^2");
  }
  requireNonNegative(rotor_drag_kg_per_rad, "rotor_drag_kg_per_rad", "N/(rad/s m/s)");
  requireNonNegative(induced_inflow_kg_per_rad, "induced_inflow_kg_per_rad", "N/(rad/s m/s)");
  requireNonNegative(translational_lift_kg_per_m, "translational_lift_kg_per_m", "N/(m/s)^2");
  requireNonNegative(flapping_kgm_per_rad, "flapping_kgm_per_rad", "N m/(rad/s m/s)");
  if (!(std::isfinite(min_rotor_thrust_N) && std::isfinite(max_rotor_thrust_N) &&
        min_rotor_thrust_N >= 0.0 && min_rotor_thrust_N < max_rotor_thrust_N)) {
    throw std::invalid_argument("vehicle config rotor thrust range is [" +
                                std::to_string(min_rotor_thrust_N) + ", " +
                                std::to_string(max_rotor_thrust_N) +
                                "] N; it needs 0 <= min_rotor_thrust_N < max_rotor_thrust_N");
  }
  if (!(4.0 * max_rotor_thrust_N > hoverThrust_N() && 4.0 * min_rotor_thrust_N < hoverThrust_N())) {
    throw std::invalid_argument(
        "vehicle config cannot hover: m g = " + std::to_string(hoverThrust_N()) +
        " N must lie strictly between 4 min_rotor_thrust_N and 4 "
        "max_rotor_thrust_N; raise the rotor thrust or lower the mass");
  }
}

}  // namespace uavsim::control
