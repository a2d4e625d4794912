#include "apps/plan_command.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/command_support.h"
#include "sim/batch/batch_folder.h"
#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/report/output_files.h"
#include "sim/report/plan_json.h"
#include "sim/scenario/sortie_plan.h"

namespace uavsim::apps {

int planCommand(const PlanOptions& o) {
  const sim::CompiledMission mission =
      sim::compileMission(o.scenario_path, parseSets(o.sets), o.load);
  const sim::Scenario& scenario = mission.scenario;
  const std::filesystem::path dir = outputDir(o.out_dir, scenario.name);
  checkOutputFolder(dir, "--out", {"plan.json"}, sim::inputFiles(scenario));
  sim::requireFolderFor(dir, sim::FolderKind::kRun, "--out");  // a plan goes beside its run
  const sim::MissionPlan plan = sim::planMission(scenario, *mission.world);
  nlohmann::ordered_json j = sim::planJson(plan, scenario.sim.seed);
  sim::addSorties(j, scenario, plan);
  sim::writeFilesAtomically(dir, {{"plan.json", j.dump(2) + "\n"}});
  std::cout << (plan.found() ? "found"
                             : "no path (" + std::string(planning::toString(plan.status)) + ")");
  if (plan.found()) std::cout << ": " << plan.path_length_m << " m";
  const sim::SortiePlan& sorties = scenario.mission.sorties;
  if (!scenario.mission.stretch.empty()) {
    std::cout << " (sortie " << scenario.mission.sortie << " of " << sorties.sorties.size() << ")";
  }
  std::cout << "\n";
  // Why, where the status alone does not say it (a path the exact geometry refused, a budget).
  if (!plan.found() &&
      (!plan.collision_detail.empty() || plan.status == planning::PlannerStatus::kSearchLimit)) {
    std::cout << "  " << sim::noPathDetail(scenario, plan) << "\n";
  }
  for (std::size_t k = 0; k < sorties.sorties.size() && !scenario.mission.stretch.empty(); ++k) {
    const sim::Sortie& s = sorties.sorties[k];
    std::cout << "sortie " << k + 1 << ": take-off point " << s.takeoff + 1 << " ["
              << s.takeoff_W.x() << ", " << s.takeoff_W.y() << ", " << s.takeoff_W.z()
              << "], spans " << s.first_span + 1 << " to " << s.last_span + 1 << " ("
              << scenario.mission.stretch[static_cast<std::size_t>(s.first_span)].from_tower
              << " to " << scenario.mission.stretch[static_cast<std::size_t>(s.last_span)].to_tower
              << ")";
    const sim::SortieEnds ends = sim::sortieEnds(scenario.mission.stretch, s);
    if (!ends.whole_spans()) {
      std::cout << ", joining its first span's pass at " << ends.from_m << " m and leaving its "
                << "last's at " << ends.to_m << " m";
    }
    std::cout << ", " << s.length_m() << " m, " << s.time_s << " s, " << s.energy_Wh << " Wh";
    if (s.reserve_pct) std::cout << ", reserve " << *s.reserve_pct << " %";
    if (s.over_time_limit) {
      std::cout << ", more than the " << *sorties.model.max_time_s
                << " s a sortie may last: flown alone, it may time out";
    }
    std::cout << "\n";
  }
  std::cout << "wrote " << (dir / "plan.json").string() << "\n";
  return 0;
}

}  // namespace uavsim::apps
