#pragma once

#include <memory>

#include "planning/ant_colony.h"
#include "planning/astar.h"
#include "planning/planner.h"

namespace uavsim::planning {

// The planners a scenario may name (planner.type).
enum class PlannerType {
  kAstar,     // optimal grid A* (AStar)
  kApfAco,    // the potential-field ant colony (AntColony)
  kStraight,  // the segment from start to goal, ignoring obstacles; needs no grid
  kApf,       // the pure potential-field descent (planApfDescent), a baseline
  kAco,       // the same ant colony without the fields (gamma = 0), a baseline
};

// Every planner type, in the order above: what the planner harness runs.
inline constexpr PlannerType kPlannerTypes[] = {PlannerType::kAstar, PlannerType::kApfAco,
                                                PlannerType::kStraight, PlannerType::kApf,
                                                PlannerType::kAco};

// The planner of `type` behind the one interface. A* reads `astar`; the two colonies read
// `colony` (aco with its gamma set to 0); apf reads the colony's field options (repulsion
// radius and which Phi), so one set of keys drives the colony and both of its baselines.
// Options are checked when solve() builds the algorithm on the problem's grid.
std::unique_ptr<Planner> makePlanner(PlannerType type, const AStarOptions& astar = {},
                                     const AntColonyOptions& colony = {});

}  // namespace uavsim::planning
