#include "sim/control_stage.h"

#include <chrono>

#include "control/gravity.h"

namespace uavsim::sim {

control::VehicleConfig controlConfig(const VehicleParams& v) {
  control::VehicleConfig c;
  c.mass_kg = v.mass_kg;
  c.inertia_diag_kgm2 = v.inertia_diag_kgm2;
  c.gravity_mps2 = control::kStandardGravity_mps2;
  c.arm_length_m = v.arm_length_m;
  c.km_over_kf_m = v.kmOverKf_m();
  c.min_rotor_thrust_N = v.min_rotor_thrust_N;
  c.max_rotor_thrust_N = v.max_rotor_thrust_N;
  return c;
}

ControlStage::ControlStage(const Scenario& s)
    : every_(s.sim.physics_hz / s.sim.control_hz),
      dt_s_(1.0 / s.sim.physics_hz * every_),
      controller_(s.controller.gains, controlConfig(s.vehicle)) {}

bool ControlStage::update(FlightData& d, const control::ReferencePoint& target) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const control::ControlOutput u = controller_.update(d.estimate, target, dt_s_);
  step_time_us_.add(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  if (u.input_fault) return false;
  d.thrust_cmd_N = u.rotor_thrust_N;
  return true;
}

bool ControlStage::updateRates(FlightData& d, double collective_N,
                               const Eigen::Vector3d& omega_B_radps) {
  const control::ControlOutput u =
      controller_.updateRates(d.estimate, collective_N, omega_B_radps, dt_s_);
  if (u.input_fault) return false;
  d.thrust_cmd_N = u.rotor_thrust_N;
  return true;
}

}  // namespace uavsim::sim
