#pragma once

#include <optional>

#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/physics/battery.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "battery": the pack feeds the motors and the avionics (vehicle.battery; none: an
// unlimited supply and this stage does nothing). Before the motors step it lowers their top
// speed with the voltage under the last load (a motor's speed at full throttle is
// proportional to its supply voltage; max_rotor_thrust holds at the nominal voltage and
// above): writes d.supply_factor. After the physics step it draws the motors' shaft power
// (d.rotor_power_W) through the motor and ESC efficiencies plus the avionics power over the
// step: writes d.battery_V and d.battery_remaining_pct.
class BatteryStage {
 public:
  explicit BatteryStage(const Scenario& scenario);

  bool enabled() const { return battery_.has_value(); }
  // The pack before the first step (full).
  void start(FlightData& d) const;
  void limit(const FlightModel& model, FlightData& d) const;
  // False once the pack has reached its cut-off (the flight ends with failure "battery").
  bool draw(const FlightModel& model, FlightData& d);
  std::optional<BatterySummary> summary() const;

 private:
  std::optional<Battery> battery_;
  double avionics_power_W_;
};

}  // namespace uavsim::sim
