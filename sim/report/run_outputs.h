#pragma once

#include <string>
#include <string_view>
#include <vector>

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
};

// The names of the files a run writes into its folder: scene.glb unless `no_scene`,
// detail.csv with `detail_log`, map.bt with `map_in_folder`.
std::vector<std::string> runOutputNames(bool no_scene, bool detail_log, bool map_in_folder);

}  // namespace uavsim::sim
