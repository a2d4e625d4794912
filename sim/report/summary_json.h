#pragma once

#include <nlohmann/json.hpp>

#include "sim/flight/flight_result.h"

namespace uavsim::sim {

// summary.json of one run, every key of SCENARIO_FORMAT.md present (null where it
// does not apply).
nlohmann::ordered_json summaryJson(const FlightResult& result);

}  // namespace uavsim::sim
