#pragma once

#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/physics/ground_effect.h"
#include "sim/physics/motor_model.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "actuate": the motors follow the held thrust command (spin-up and spin-down lags,
// saturation, the top speed the supply allows) and the ground effect scales each rotor's thrust
// at the current pose. Reads d.thrust_cmd_N, d.x and d.supply_factor; writes d.rotor_*, which
// the physics step then flies.
class ActuationStage {
 public:
  // The flight starts at rest, its rotors at hover speed.
  ActuationStage(const Scenario& scenario, double dt_s);

  // The rotors before the first step (at hover speed, no acceleration).
  void start(FlightData& d) const;
  void update(const FlightModel& model, FlightData& d);

  const MotorModel& motors() const { return motors_; }

 private:
  void publish(FlightData& d) const;

  MotorModel motors_;
  GroundEffect ground_effect_;
};

}  // namespace uavsim::sim
