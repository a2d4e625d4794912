#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace uavsim::planning {

// The planners a scenario may name (planner.type). planning/ builds the first five
// (kPlanningPlanners, makePlanner); the sampling planners are OMPL's, planned against the world's
// geometry, which planning/ does not have: sim/sampling/ builds them (sim::makeSamplingPlanner),
// and their rows are sim::kSamplingPlanners. sim::kPlanners (sim/scenario/planner_types.h) joins
// both tables, and is what the loader, the command line, the Python module and the docs read.
enum class PlannerType {
  kAstar,            // optimal grid A* (AStar, or JumpPointSearch)
  kApfAco,           // the potential-field ant colony (AntColony)
  kStraight,         // the segment from start to goal, ignoring obstacles; needs no grid
  kApf,              // the pure potential-field descent (planApfDescent), a baseline
  kAco,              // the same ant colony without the fields (gamma = 0), a baseline
  kRrtStar,          // RRT*
  kInformedRrtStar,  // Informed RRT*
  kBitStar,          // BIT*
  kPrmStar,          // PRM*
  kRrtConnect,       // RRT-Connect, a fast feasible baseline (no optimisation)
};

// How a planner plans: on the inflated grid, by sampling the continuous space against the exact
// geometry, or not at all (the straight segment).
enum class PlannerKind { kGrid, kSampling, kStraight };

// Which factory builds a planner type.
enum class PlannerFactory {
  kPlanning,  // planning::makePlanner (planning/planner_factory.h)
  kSampling,  // sim::makeSamplingPlanner (sim/sampling/sampling_planner.h)
};

// One planner type: the contract's name, how it plans, whether its search reads the grid (a
// sampling planner's does not; its path is still smoothed against the grid's distance field),
// whether it keeps an array over every cell of it (so that the grid's cost is its volume, which the
// loader bounds before anything is allocated) and which factory builds it.
struct PlannerInfo {
  std::string_view name;
  PlannerType type;
  PlannerKind kind;
  bool needs_grid;
  bool reads_every_cell;
  PlannerFactory factory;
};

// planning/'s own planners, in the order of PlannerType: what the planner harness runs.
inline constexpr PlannerInfo kPlanningPlanners[] = {
    {"astar", PlannerType::kAstar, PlannerKind::kGrid, true, false, PlannerFactory::kPlanning},
    {"apf_aco", PlannerType::kApfAco, PlannerKind::kGrid, true, true, PlannerFactory::kPlanning},
    {"straight", PlannerType::kStraight, PlannerKind::kStraight, false, false,
     PlannerFactory::kPlanning},
    {"apf", PlannerType::kApf, PlannerKind::kGrid, true, true, PlannerFactory::kPlanning},
    {"aco", PlannerType::kAco, PlannerKind::kGrid, true, true, PlannerFactory::kPlanning},
};

// The row of `type` in `table`, or null.
constexpr const PlannerInfo* findPlanner(std::span<const PlannerInfo> table, PlannerType type) {
  for (const PlannerInfo& p : table) {
    if (p.type == type) return &p;
  }
  return nullptr;
}

// Every planner type of planning/'s table, in its order.
inline constexpr auto kPlannerTypes = [] {
  std::array<PlannerType, std::size(kPlanningPlanners)> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = kPlanningPlanners[i].type;
  return out;
}();

}  // namespace uavsim::planning
