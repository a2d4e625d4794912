#include "apps/plan_command.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/command_support.h"
#include "sim/batch/batch_folder.h"
#include "sim/mission_geometry.h"
#include "sim/mission_planner.h"
#include "sim/report/output_files.h"
#include "sim/report/plan_json.h"

namespace uavsim::apps {

int planCommand(const PlanOptions& o) {
  const sim::Scenario scenario = sim::loadMission(o.scenario_path, parseSets(o.sets));
  const std::filesystem::path dir = outputDir(o.out_dir, scenario.name);
  checkOutputFolder(dir, "--out", {"plan.json"}, sim::inputFiles(scenario));
  sim::requireFolderFor(dir, sim::FolderKind::kRun, "--out");  // a plan goes beside its run
  const sim::MissionPlan plan = sim::planMission(scenario);
  const nlohmann::ordered_json j = sim::planJson(plan, scenario.sim.seed);
  sim::writeFilesAtomically(dir, {{"plan.json", j.dump(2) + "\n"}});
  std::cout << (plan.found() ? "found"
                             : "no path (" + std::string(planning::toString(plan.status)) + ")");
  if (plan.found()) std::cout << ": " << plan.path_length_m << " m";
  std::cout << "\nwrote " << (dir / "plan.json").string() << "\n";
  return 0;
}

}  // namespace uavsim::apps
