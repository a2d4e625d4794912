#include "sim/flight/actuation_stage.h"

#include "sim/world/world_physics.h"

namespace uavsim::sim {

ActuationStage::ActuationStage(const Scenario& s, double dt_s)
    : motors_(s.vehicle, dt_s), ground_effect_(groundEffectOf(s.vehicle, s.world)) {
  motors_.reset(motors_.hoverSpeed_radps());  // the flight starts at rest, rotors at hover speed
}

void ActuationStage::update(const FlightData& d, PhysicsWorld& physics) {
  motors_.step(d.thrust_cmd_N);
  thrust_factors_ = ground_effect_.factors(d.x.p_W, d.x.q_WB);
  physics.setRotorThrustFactors(thrust_factors_);
}

}  // namespace uavsim::sim
