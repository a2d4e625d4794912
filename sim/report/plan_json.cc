#include "sim/report/plan_json.h"

#include <string>
#include <vector>

namespace uavsim::sim {
namespace {

nlohmann::ordered_json points(const std::vector<Eigen::Vector3d>& ps) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Eigen::Vector3d& p : ps) out.push_back({p.x(), p.y(), p.z()});
  return out;
}

}  // namespace

nlohmann::ordered_json planJson(const MissionPlan& plan, std::uint64_t seed) {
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
  j["seed"] = seed;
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
  return j;
}

}  // namespace uavsim::sim
