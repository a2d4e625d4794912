#include "sim/mission_planner.h"

#include <chrono>

#include "planning/astar.h"
#include "planning/line_of_sight.h"
#include "sim/load_error.h"
#include "sim/world_grid.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

planning::AStarOptions astarOptions(const AstarParams& p) {
  planning::AStarOptions o;
  o.connectivity = static_cast<planning::Connectivity>(p.connectivity);
  o.heuristic = p.heuristic == Heuristic::kOctile ? planning::Heuristic::kOctile
                                                  : planning::Heuristic::kEuclidean;
  return o;
}

}  // namespace

Eigen::Vector3d missionGoal(const Scenario& s) { return s.mission.goal_W; }

MissionPlan planMission(const Scenario& s) {
  MissionPlan plan;
  const Eigen::Vector3d start_W = s.mission.start_W;
  const Eigen::Vector3d goal_W = missionGoal(s);
  if (s.planner.type == PlannerType::kStraight) {
    const auto t0 = Clock::now();
    plan.planner = "straight";
    plan.status = planning::PlannerStatus::kFound;
    plan.path_W = {start_W, goal_W};
    plan.path_length_m = polylineLength(plan.path_W);
    plan.time_ms = millisecondsSince(t0);
    return plan;
  }
  if (s.planner.type != PlannerType::kAstar) {
    throw LoadError(s.file, 0, 0,
                    "scenario.planner.type: only 'astar' and 'straight' are available in this "
                    "build");
  }
  plan.planner = "astar";
  const auto t_grid = Clock::now();
  const WorldGrid grid = buildWorldGrid(s.world, s.planner.resolution_m,
                                        s.planner.safety_radius_m + s.vehicle.collision_radius_m);
  plan.grid = grid.blocked.geometry();
  plan.grid_ms = millisecondsSince(t_grid);

  planning::AStar astar(grid.blocked, astarOptions(s.planner.astar));
  const planning::AStarResult result = astar.planWorld(start_W, goal_W);
  plan.status = result.status;
  plan.nodes_expanded = result.nodes_expanded;
  plan.time_ms = result.time_ms;
  if (!result.found()) return plan;
  plan.grid_path_W = planning::cellCenters_W(*plan.grid, result.path);
  const std::vector<Eigen::Vector3i> shortcut = planning::shortcutPath(grid.blocked, result.path);
  // Fly from the exact start to the exact goal through the shortcut's interior corners.
  plan.path_W = planning::cellCenters_W(*plan.grid, shortcut);
  plan.path_W.front() = start_W;
  plan.path_W.back() = goal_W;
  if (plan.path_W.size() == 1) plan.path_W.push_back(goal_W);
  plan.path_length_m = polylineLength(plan.path_W);
  return plan;
}

}  // namespace uavsim::sim
