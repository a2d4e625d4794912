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
  // Sampling-based comparators in continuous space (OMPL). planning/ has no world geometry, so
  // makePlanner does not build them: sim/sampling/ does (makeSamplingPlanner).
  kRrtStar,          // RRT*
  kInformedRrtStar,  // Informed RRT*
  kBitStar,          // BIT*
  kPrmStar,          // PRM*
  kRrtConnect,       // RRT-Connect, a fast feasible baseline (no optimisation)
};

// True for the OMPL planner types, which plan against the world's geometry, not a grid.
constexpr bool isSamplingPlanner(PlannerType type) {
  return type == PlannerType::kRrtStar || type == PlannerType::kInformedRrtStar ||
         type == PlannerType::kBitStar || type == PlannerType::kPrmStar ||
         type == PlannerType::kRrtConnect;
}

// How the grid planner (astar) searches: jump point search, or A* expanding every cell (the same
// costs; jump point search only with 26 neighbours: with 6 or 18 it is A*).
enum class GridSearch { kAStar, kJumpPoint };

// Every planner type, in the order above: what the planner harness runs.
inline constexpr PlannerType kPlannerTypes[] = {PlannerType::kAstar, PlannerType::kApfAco,
                                                PlannerType::kStraight, PlannerType::kApf,
                                                PlannerType::kAco};

// The planner of `type` behind the one interface. A* reads `astar` and `search`; the two colonies
// read `colony` (aco with its gamma set to 0); apf reads the colony's field options (repulsion
// radius and which Phi), so one set of keys drives the colony and both of its baselines.
// Options are checked when solve() builds the algorithm on the problem's grid. Throws
// std::invalid_argument for a sampling planner type (isSamplingPlanner).
std::unique_ptr<Planner> makePlanner(PlannerType type, const AStarOptions& astar = {},
                                     const AntColonyOptions& colony = {},
                                     GridSearch search = GridSearch::kJumpPoint);

}  // namespace uavsim::planning
