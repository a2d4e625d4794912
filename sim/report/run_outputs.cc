#include "sim/report/run_outputs.h"

namespace uavsim::sim {

std::vector<std::string> runOutputNames(bool no_scene, bool detail_log, bool map_in_folder) {
  std::vector<std::string> names;
  for (const RunOutputFile& f : kRunOutputFiles) {
    if ((f.name == "scene.glb" && no_scene) || (f.name == "detail.csv" && !detail_log) ||
        (f.name == "map.bt" && !map_in_folder)) {
      continue;
    }
    names.emplace_back(f.name);
  }
  return names;
}

}  // namespace uavsim::sim
