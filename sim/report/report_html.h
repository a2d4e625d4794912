#pragma once

#include <string>

#include "sim/flight_result.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Escapes &, <, >, " and ' for HTML text and attribute values (the same as escapeXml()).
std::string htmlEscape(const std::string& text);

// report.html of one run, self-contained and offline (inline SVG and CSS, no script, no
// fetch): the header (scenario, world, seed, outcome, the command that reproduces the
// run), a top view, a side view, tracking error, clearance, rotor thrusts and wind, the
// last seconds of a landing, and the clearance and collision tables. Long flights are
// decimated (min-max per pixel column, Douglas-Peucker for paths), so a 10-minute flight
// stays well under 5 MB. Every string from the scenario or world is escaped.
std::string reportHtml(const FlightResult& result, const Scenario& scenario,
                       const std::string& command);

// The page's style sheet, shared with the batch report.
const char* reportCss();

}  // namespace uavsim::sim
