#include "sim/report/run_outputs.h"

#include <algorithm>
#include <stdexcept>

#include "sim/report/clearance_csv.h"
#include "sim/report/coverage_csv.h"
#include "sim/report/detail_csv.h"
#include "sim/report/report_html.h"
#include "sim/report/scene_glb.h"
#include "sim/report/summary_json.h"
#include "sim/report/trajectory_csv.h"

namespace uavsim::sim {

std::vector<std::string> runOutputNames(const Scenario& s, const RunOutputOptions& o) {
  std::vector<std::string> names;
  for (const RunOutputFile& f : kRunOutputFiles) {
    if ((f.name == "scene.glb" && !o.scene) || (f.name == "detail.csv" && !s.sim.detail_log) ||
        (f.name == "map.bt" && !(s.sim.save_map && o.map_in_folder)) ||
        (f.name == "coverage.csv" && !s.camera)) {
      continue;
    }
    names.emplace_back(f.name);
  }
  return names;
}

std::vector<std::pair<std::string, std::string>> runOutputs(const FlightResult& result,
                                                            const Scenario& scenario,
                                                            const std::string& command,
                                                            const std::vector<std::string>& names) {
  const bool scene_wanted = std::find(names.begin(), names.end(), "scene.glb") != names.end();
  const std::string scene = scene_wanted ? flightSceneGlb(result, scenario) : std::string();
  const auto contents = [&](const std::string& name) -> std::string {
    if (name == "summary.json") return summaryJson(result).dump(2) + "\n";
    if (name == "trajectory.csv") return trajectoryCsv(result);
    if (name == "clearance.csv") return clearanceCsv(result);
    if (name == "scene.glb") return scene;
    if (name == "report.html") return reportHtml(result, scenario, command, scene);
    if (name == "detail.csv") return detailCsv(result);
    if (name == "map.bt") return result.map_bt;
    if (name == "coverage.csv") return coverageCsv(result);
    throw std::invalid_argument("runOutputs: no run output '" + name + "'");
  };
  std::vector<std::pair<std::string, std::string>> files;
  for (const std::string& name : names) files.emplace_back(name, contents(name));
  return files;
}

}  // namespace uavsim::sim
