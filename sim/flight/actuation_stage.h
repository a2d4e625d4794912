#pragma once

#include "sim/flight/flight_data.h"
#include "sim/physics/ground_effect.h"
#include "sim/physics/motor_model.h"
#include "sim/physics/physics_world.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "actuate": the motors follow the held thrust command (spin-up and spin-down lags,
// saturation) and the ground effect scales each rotor's thrust at the current pose. Reads
// d.thrust_cmd_N and d.x; sets the rotor thrust factors in `physics`, whose step then takes
// the rotor speeds.
class ActuationStage {
 public:
  ActuationStage(const Scenario& scenario, double dt_s);

  void update(const FlightData& d, PhysicsWorld& physics);

  // The top rotor speed the supply allows from now on (BatteryStage).
  void setMaxRotorSpeed_radps(double speed_radps) { motors_.setMaxSpeed_radps(speed_radps); }

  const MotorModel& motors() const { return motors_; }
  const Eigen::Vector4d& thrustFactors() const { return thrust_factors_; }

 private:
  MotorModel motors_;
  GroundEffect ground_effect_;
  Eigen::Vector4d thrust_factors_ = Eigen::Vector4d::Ones();
};

}  // namespace uavsim::sim
