#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planning/grid_geometry.h"
#include "planning/planner_status.h"
#include "sim/scenario.h"

namespace uavsim::sim {

// What planning a scenario's mission produced (plan.json and the planning block of
// summary.json).
struct MissionPlan {
  std::string planner;  // the contract's name: "astar", "straight", ...
  planning::PlannerStatus status = planning::PlannerStatus::kNoPath;
  std::optional<planning::GridGeometry> grid;  // none for the straight planner
  std::vector<Eigen::Vector3d> grid_path_W;    // the raw path, cell centres
  std::vector<Eigen::Vector3d> path_W;         // what the vehicle flies: the shortcut path,
                                               // from the exact start to the exact goal
  std::vector<Eigen::Vector3d> smoothed_W;     // the smoothed curve sampled; empty without
  double time_ms = 0.0;                        // the search
  double grid_ms = 0.0;                        // voxelising, distance field, inflation
  std::optional<std::int64_t> nodes_expanded;
  std::optional<int> iterations;
  double path_length_m = 0.0;  // of the path flown

  bool found() const { return status == planning::PlannerStatus::kFound; }
};

// Plans the mission of `scenario` with its planner. A planner that finds no path
// returns a plan with that status (not an exception).
// Throws LoadError for a planner this build does not provide.
MissionPlan planMission(const Scenario& scenario);

// The point the planner plans to: the goal of a goto mission.
Eigen::Vector3d missionGoal(const Scenario& scenario);

}  // namespace uavsim::sim
