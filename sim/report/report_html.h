#pragma once

#include <string>

#include "sim/flight/flight_result.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Escapes &, <, >, " and ' for HTML text and attribute values (the same as escapeXml()).
std::string htmlEscape(const std::string& text);

// report.html of one run, self-contained and offline (inline SVG, CSS and script, no
// fetch): the header (scenario, world, seed, outcome, the command that reproduces the
// run), a top view, a side view, tracking error, clearance, rotor thrusts and wind, the
// last seconds of a landing, and the clearance and collision tables. Long flights are
// decimated (min-max per pixel column, Douglas-Peucker for paths), so a 10-minute flight
// stays well under 5 MB. With `scene_glb` (the run's scene.glb) the report gains a 3D view
// after the summary (viewer_html.h); a 10-minute flight with it stays under 3 MB. Where
// scripts are off the 3D view stays hidden and the rest reads as before. Every string from
// the scenario or world is escaped.
std::string reportHtml(const FlightResult& result, const Scenario& scenario,
                       const std::string& command, const std::string& scene_glb = "");

// The page's style sheet, shared with the batch report.
const char* reportCss();

}  // namespace uavsim::sim
