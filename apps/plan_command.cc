#include "apps/plan_command.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/command_support.h"
#include "sim/mission_geometry.h"
#include "sim/mission_planner.h"
#include "sim/report/output_files.h"

namespace uavsim::apps {
namespace {

nlohmann::ordered_json points(const std::vector<Eigen::Vector3d>& ps) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Eigen::Vector3d& p : ps) out.push_back({p.x(), p.y(), p.z()});
  return out;
}

}  // namespace

int planCommand(const PlanOptions& o) {
  const sim::Scenario scenario = sim::loadMission(o.scenario_path, parseSets(o.sets));
  checkOutputFolder(outputDir(o.out_dir, scenario.name), "--out");
  const sim::MissionPlan plan = sim::planMission(scenario);
  nlohmann::ordered_json j;
  j["planner"] = plan.planner;
  j["found"] = plan.found();
  j["status"] = std::string(planning::toString(plan.status));
  j["path_length_m"] = plan.found() ? nlohmann::ordered_json(plan.path_length_m) : nullptr;
  j["time_ms"] = plan.time_ms;
  j["grid_ms"] = plan.grid_ms;
  j["nodes_expanded"] =
      plan.nodes_expanded ? nlohmann::ordered_json(*plan.nodes_expanded) : nullptr;
  j["iterations"] = plan.iterations ? nlohmann::ordered_json(*plan.iterations) : nullptr;
  j["seed"] = scenario.sim.seed;
  if (plan.grid) {
    const Eigen::Vector3i& n = plan.grid->size();
    const Eigen::Vector3d& o_W = plan.grid->origin_W();
    j["grid"] = {{"size", {n.x(), n.y(), n.z()}},
                 {"resolution", plan.grid->resolution_m()},
                 {"origin", {o_W.x(), o_W.y(), o_W.z()}}};
  } else {
    j["grid"] = nullptr;
  }
  j["path"] = points(plan.grid ? plan.grid_path_W : plan.path_W);
  j["shortcut"] = points(plan.path_W);
  j["smoothed"] = points(plan.smoothed_W);
  const std::filesystem::path dir = outputDir(o.out_dir, scenario.name);
  sim::writeFilesAtomically(dir, {{"plan.json", j.dump(2) + "\n"}});
  std::cout << (plan.found() ? "found"
                             : "no path (" + std::string(planning::toString(plan.status)) + ")");
  if (plan.found()) std::cout << ": " << plan.path_length_m << " m";
  std::cout << "\nwrote " << (dir / "plan.json").string() << "\n";
  return 0;
}

}  // namespace uavsim::apps
