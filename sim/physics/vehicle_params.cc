#include "sim/physics/vehicle_params.h"

#include <cmath>
#include <stdexcept>

namespace uavsim::sim {

double VehicleParams::maxRotorSpeed_radps() const {
  return std::sqrt(max_rotor_thrust_N / kf_N_per_radps2);
}

double VehicleParams::minRotorSpeed_radps() const {
  return std::sqrt(min_rotor_thrust_N / kf_N_per_radps2);
}

VehicleParams vehiclePreset(const std::string& name) {
  if (name == "f450") return VehicleParams{};
  throw std::invalid_argument("unknown vehicle preset '" + name + "' (expected: f450)");
}

}  // namespace uavsim::sim
