#pragma once

#include <string>

#include "sim/flight/flight_result.h"

namespace uavsim::sim {

// clearance.csv of one run: `name,class,min_m,time_s,x,y,z`, one row per object, line,
// pad and the ground, with the vehicle position at the moment of each minimum.
std::string clearanceCsv(const FlightResult& result);

// RFC 4180: `s` quoted when it holds a comma, quote or line break (the run's CSV files).
std::string csvField(const std::string& s);

}  // namespace uavsim::sim
