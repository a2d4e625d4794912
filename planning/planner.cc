#include "planning/planner.h"

namespace uavsim::planning {

PlanningProblem::PlanningProblem(const OccupancyGrid& blocked, const Eigen::Vector3d& start_W,
                                 const Eigen::Vector3d& goal_W, std::uint64_t seed)
    : blocked_(&blocked), start_W_(start_W), goal_W_(goal_W), seed_(seed) {
  const GridGeometry& g = blocked.geometry();
  // (-1, -1, -1) rather than cellOf(): a point outside the closed bounds must stay outside.
  start_ = g.cellContaining(start_W).value_or(Eigen::Vector3i::Constant(-1));
  goal_ = g.cellContaining(goal_W).value_or(Eigen::Vector3i::Constant(-1));
}

PlanningProblem::PlanningProblem(const BrickGrid& blocked, const Eigen::Vector3d& start_W,
                                 const Eigen::Vector3d& goal_W, std::uint64_t seed)
    : bricks_(&blocked), start_W_(start_W), goal_W_(goal_W), seed_(seed) {
  const GridGeometry& g = blocked.geometry();
  start_ = g.cellContaining(start_W).value_or(Eigen::Vector3i::Constant(-1));
  goal_ = g.cellContaining(goal_W).value_or(Eigen::Vector3i::Constant(-1));
}

PlanningProblem PlanningProblem::betweenCells(const OccupancyGrid& blocked,
                                              const Eigen::Vector3i& start,
                                              const Eigen::Vector3i& goal, std::uint64_t seed) {
  PlanningProblem p;
  p.blocked_ = &blocked;
  p.start_ = start;
  p.goal_ = goal;
  p.start_W_ = blocked.geometry().cellCenter_W(start);
  p.goal_W_ = blocked.geometry().cellCenter_W(goal);
  p.seed_ = seed;
  return p;
}

PlanningProblem PlanningProblem::withoutGrid(const Eigen::Vector3d& start_W,
                                             const Eigen::Vector3d& goal_W, std::uint64_t seed) {
  PlanningProblem p;
  p.start_W_ = start_W;
  p.goal_W_ = goal_W;
  p.seed_ = seed;
  return p;
}

}  // namespace uavsim::planning
