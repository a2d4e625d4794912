#include "sim/flight/actuation_stage.h"

#include "sim/world/world_physics.h"

namespace uavsim::sim {

ActuationStage::ActuationStage(const Scenario& s, double dt_s)
    : motors_(s.vehicle, dt_s), ground_effect_(groundEffectOf(s.vehicle, s.world)) {
  motors_.reset(motors_.hoverSpeed_radps());
}

void ActuationStage::start(FlightData& d) const {
  publish(d);
  d.rotor_thrust_factors.setOnes();
}

void ActuationStage::update(const FlightModel& /*model*/, FlightData& d) {
  // The same product the supply's sag gives; 1 (no battery) leaves the rated top speed.
  motors_.setMaxSpeed_radps(d.supply_factor * motors_.ratedMaxSpeed_radps());
  motors_.step(d.thrust_cmd_N);
  d.rotor_thrust_factors = ground_effect_.factors(d.x.p_W, d.x.q_WB);
  publish(d);
}

void ActuationStage::publish(FlightData& d) const {
  d.rotor_speed_radps = motors_.speed_radps();
  d.rotor_accel_radps2 = motors_.acceleration_radps2();
  d.rotor_thrust_N = motors_.thrust_N();
  d.rotor_power_W = motors_.mechanicalPower_W();
}

}  // namespace uavsim::sim
