#pragma once

#include <optional>

#include "sim/flight/actuation_stage.h"
#include "sim/flight/flight_result.h"
#include "sim/physics/battery.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "battery": the pack feeds the motors and the avionics (vehicle.battery; none: an
// unlimited supply and this stage does nothing). Before the motors step it lowers their top
// speed with the voltage under the last load (a motor's speed at full throttle is
// proportional to its supply voltage; max_rotor_thrust holds at the nominal voltage and
// above); after the physics step it draws the motors' shaft power through the motor and ESC
// efficiencies plus the avionics power over the step.
class BatteryStage {
 public:
  explicit BatteryStage(const Scenario& scenario);

  bool enabled() const { return battery_.has_value(); }
  void limit(ActuationStage& actuation) const;
  // False once the pack has reached its cut-off (the flight ends with failure "battery").
  bool draw(const MotorModel& motors, double dt_s);
  std::optional<BatterySummary> summary() const;
  // The voltage under the last load and the state of charge (%); none without a battery.
  std::optional<double> voltage_V() const;
  std::optional<double> remaining_pct() const;

 private:
  std::optional<Battery> battery_;
  double avionics_power_W_;
};

}  // namespace uavsim::sim
