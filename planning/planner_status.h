#pragma once

#include <string_view>

namespace uavsim::planning {

// How a planning query ended. Every value is a normal outcome that a planner reports instead
// of throwing (the OMPL PlannerStatus habit); only bad arguments throw.
enum class PlannerStatus {
  kFound,         // a path from start to goal
  kNoPath,        // start and goal are valid but not connected
  kStartBlocked,  // the start cell is occupied (or inflated)
  kGoalBlocked,   // the goal cell is occupied (or inflated)
  kStartOutside,  // the start is not in the grid
  kGoalOutside,   // the goal is not in the grid
  kLocalMinimum,  // a descent (the apf planner) stopped where no neighbour improves the field
  kSearchLimit,   // the search reached its expansion budget (AStarOptions) without the goal
  kStopped,       // its termination condition stopped the search (PlannerTermination) first
};

// Stable snake_case names for files and logs: "found", "no_path", "start_blocked", ...
constexpr std::string_view toString(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kFound:
      return "found";
    case PlannerStatus::kNoPath:
      return "no_path";
    case PlannerStatus::kStartBlocked:
      return "start_blocked";
    case PlannerStatus::kGoalBlocked:
      return "goal_blocked";
    case PlannerStatus::kStartOutside:
      return "start_outside";
    case PlannerStatus::kGoalOutside:
      return "goal_outside";
    case PlannerStatus::kLocalMinimum:
      return "local_minimum";
    case PlannerStatus::kSearchLimit:
      return "search_limit";
    case PlannerStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

}  // namespace uavsim::planning
