#pragma once

#include <string>

#include "sim/flight/flight_result.h"

namespace uavsim::sim {

// The column line of detail.csv (sim.detail_log: true): one row per physics step, the state
// at t (body rates in body axes, q_WB as w, x, y, z), the rotor speeds (rad/s) and
// accelerations (rad/s^2) held over the step from t to t + dt, the ground-effect thrust
// factors and the wind at the vehicle.
extern const char* const kDetailCsvHeader;

// detail.csv of one run; numbers with 17 significant digits, so a replay starts exactly.
std::string detailCsv(const FlightResult& result);

}  // namespace uavsim::sim
