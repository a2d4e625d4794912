#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/flight_result.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// The files of one run, for `uavsim run` and the Python module's Result.write alike.
struct RunOutputOptions {
  bool scene = true;          // scene.glb and the report's 3D view (run --no-scene: neither)
  bool map_in_folder = true;  // sim.save_map's map.bt beside the others (--save-map PATH: not)
};

// What a run writes, in writing order: summary.json, trajectory.csv, clearance.csv,
// scene.glb, report.html, then detail.csv (sim.detail_log) and map.bt (sim.save_map).
std::vector<std::string> runOutputNames(const Scenario& scenario, const RunOutputOptions& options);

// The contents of the files `names` (of runOutputNames) of a flight of `scenario`; `command`
// is the command line the report shows.
std::vector<std::pair<std::string, std::string>> runOutputs(const FlightResult& result,
                                                            const Scenario& scenario,
                                                            const std::string& command,
                                                            const std::vector<std::string>& names);

}  // namespace uavsim::sim
