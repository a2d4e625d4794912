#pragma once

#include <string>

#include "sim/flight_result.h"
#include "sim/scenario.h"

namespace uavsim::sim {

// Escapes &, <, >, " and ' for HTML text and attribute values.
std::string htmlEscape(const std::string& text);

// report.html of one run: self-contained (inline SVG, no script, no fetch), with the
// summary as a table and position against reference over time. `command` is the
// command line that reproduces the run.
std::string reportHtml(const FlightResult& result, const Scenario& scenario,
                       const std::string& command);

}  // namespace uavsim::sim
