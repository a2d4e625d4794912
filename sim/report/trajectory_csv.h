#pragma once

#include <string>

#include "sim/flight_result.h"

namespace uavsim::sim {

// The column line of trajectory.csv (SCENARIO_FORMAT.md).
extern const char* const kTrajectoryCsvHeader;

// trajectory.csv of one run: the header and one row per logged step. Numbers are
// printed with enough digits to round-trip; an absent clearance is an empty field.
std::string trajectoryCsv(const FlightResult& result);

}  // namespace uavsim::sim
