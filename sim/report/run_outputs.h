#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/flight/flight_result.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// A file `uavsim run` writes into its output folder.
struct RunOutputFile {
  std::string_view name;
  std::string_view what;
  std::string_view when;  // empty: always
};

// Every file a run writes, in the order it writes them: one list for the command, its help
// and every other writer of a run's outputs.
inline constexpr RunOutputFile kRunOutputFiles[] = {
    {"summary.json", "the run's metrics (SCENARIO_FORMAT.md)", ""},
    {"trajectory.csv", "the logged state, reference, rotors, estimate and battery at sim.log_hz",
     ""},
    {"clearance.csv", "each object's minimum clearance, when and where", ""},
    {"scene.glb", "glTF 2.0 of the world, the paths and the flight", "unless --no-scene"},
    {"report.html", "the self-contained report", ""},
    {"detail.csv", "the state and rotors at every physics step (or at sim.detail_log_hz)",
     "with sim.detail_log: true"},
    {"map.bt", "the final online map (OctoMap)", "with sim.save_map: true"},
    {"coverage.csv", "each inspection sample: seen, its best GSD and when (docs/inspection.md)",
     "with vehicle.payload.camera"},
};

// The files of one run, for `uavsim run` and the Python module's Result.write alike.
struct RunOutputOptions {
  bool scene = true;          // scene.glb and the report's 3D view (run --no-scene: neither)
  bool map_in_folder = true;  // sim.save_map's map.bt beside the others (--save-map PATH: not)
};

// What a run of `scenario` writes, in kRunOutputFiles' order: scene.glb with options.scene,
// detail.csv with sim.detail_log, map.bt with sim.save_map and options.map_in_folder.
std::vector<std::string> runOutputNames(const Scenario& scenario, const RunOutputOptions& options);

// The contents of the files `names` (of runOutputNames) of a flight of `scenario`; `command`
// is the command line the report shows.
std::vector<std::pair<std::string, std::string>> runOutputs(const FlightResult& result,
                                                            const Scenario& scenario,
                                                            const std::string& command,
                                                            const std::vector<std::string>& names);

}  // namespace uavsim::sim
