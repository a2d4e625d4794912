#pragma once

#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {

// What a vehicle needs to fly level at a steady airspeed, from its own model (docs/osm.md,
// "Sorties"): the pitch and the rotor speed (four equal rotors) at which thrust, the rotor
// aerodynamics of vehicle.aero and the body drag balance the weight, found by Newton's method
// on the force balance; the shaft power 4 km w^3 the motors then give, and the electrical power
// the pack then supplies (through the motor and ESC efficiencies, plus avionics_power).
struct LevelFlight {
  double pitch_rad = 0.0;
  double rotor_speed_radps = 0.0;
  double shaft_power_W = 0.0;
  double electrical_power_W = 0.0;  // without a battery: shaft power plus avionics
};
LevelFlight levelFlight(const VehicleParams& vehicle, double airspeed_mps);

// What `battery` delivers at a constant electrical power from full to its cut-off, drawn as the
// flight's battery stage draws it (Battery::drawPower, here in 0.1 s steps).
struct Endurance {
  double time_s = 0.0;
  double energy_Wh = 0.0;
};
Endurance enduranceAt(const BatteryParams& battery, double power_W);

// The state of charge (1 - charge drawn / capacity, the summary's battery.remaining_pct / 100)
// after drawing power_W for time_s from full; 0 once the pack is cut off.
double chargeLeftAfter(const BatteryParams& battery, double power_W, double time_s);

}  // namespace uavsim::sim
