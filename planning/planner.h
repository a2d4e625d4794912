#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "planning/brick_grid.h"
#include "planning/occupancy_grid.h"
#include "planning/planner_status.h"
#include "planning/planner_termination.h"

namespace uavsim::planning {

// One planning query, built once and handed to any planner (OMPL's ProblemDefinition): where
// from, where to, on which grid, with which random stream.
class PlanningProblem {
 public:
  // A query on `blocked`, the grid a planner may not enter (the occupancy inflated by the safety
  // radius and the vehicle's), between the cells containing start_W and goal_W
  // (GridGeometry::cellContaining). An end outside the grid gets the cell (-1, -1, -1), which the
  // grid planners report as kStartOutside or kGoalOutside. Keeps a reference to `blocked`: it
  // must outlive the problem.
  PlanningProblem(const OccupancyGrid& blocked, const Eigen::Vector3d& start_W,
                  const Eigen::Vector3d& goal_W, std::uint64_t seed = 0);
  // The same on a grid computed where the search goes (the jump point search's). A planner that
  // reads every cell makes the dense grid of it.
  PlanningProblem(const BrickGrid& blocked, const Eigen::Vector3d& start_W,
                  const Eigen::Vector3d& goal_W, std::uint64_t seed = 0);
  // A query between two cells of `blocked` (either may lie outside it); the world ends are their
  // centres.
  static PlanningProblem betweenCells(const OccupancyGrid& blocked, const Eigen::Vector3i& start,
                                      const Eigen::Vector3i& goal, std::uint64_t seed = 0);
  // A query without a grid, which only a planner that ignores obstacles (straight) solves.
  static PlanningProblem withoutGrid(const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                                     std::uint64_t seed = 0);

  // Null for a problem without a grid; one of them for a problem with one.
  const OccupancyGrid* blocked() const { return blocked_; }
  const BrickGrid* bricks() const { return bricks_; }
  bool hasGrid() const { return blocked_ != nullptr || bricks_ != nullptr; }
  // The grid's geometry; the problem must have one.
  const GridGeometry& geometry() const {
    return blocked_ != nullptr ? blocked_->geometry() : bricks_->geometry();
  }
  const Eigen::Vector3d& start_W() const { return start_W_; }
  const Eigen::Vector3d& goal_W() const { return goal_W_; }
  // The ends' cells; meaningful only with a grid.
  const Eigen::Vector3i& start() const { return start_; }
  const Eigen::Vector3i& goal() const { return goal_; }
  // For randomised planners (the ant colony): the seed of their one stream.
  std::uint64_t seed() const { return seed_; }

 private:
  PlanningProblem() = default;

  const OccupancyGrid* blocked_ = nullptr;
  const BrickGrid* bricks_ = nullptr;
  Eigen::Vector3d start_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i start_ = Eigen::Vector3i::Constant(-1);
  Eigen::Vector3i goal_ = Eigen::Vector3i::Constant(-1);
  std::uint64_t seed_ = 0;
};

// What every planner returns (OMPL's PlannerStatus plus the solution and its statistics).
// Counters a planner does not have stay empty.
struct PlannerResult {
  PlannerStatus status = PlannerStatus::kNoPath;
  // Grid planners: the cells from the start's to the goal's, both included, each step a legal
  // move of the grid. Empty unless found, and always for a planner without a grid.
  std::vector<Eigen::Vector3i> path;
  // The path in the world frame: the centres of `path`'s cells, or for a planner without a grid
  // its own points from start_W to goal_W. Empty unless found.
  std::vector<Eigen::Vector3d> path_W;
  double length_m = std::numeric_limits<double>::infinity();  // of path_W; +infinity unless found
  // What the planner ranks paths by, in metres: the length for A*, L + omega / C for the ant
  // colony; the length for apf and straight, which rank nothing. +infinity unless found.
  double cost_m = std::numeric_limits<double>::infinity();
  // A*: nodes expanded; ant colony: cells entered by all ants; apf: cells of the descent (also
  // when it is stuck).
  std::optional<std::int64_t> nodes_expanded;
  std::optional<int> iterations;      // ant colony: iterations run
  std::optional<int> best_iteration;  // ant colony: the 1-based iteration of the final best; 0
                                      // if none
  // Ant colony: after each iteration, the best cost found so far (+infinity until an ant
  // arrives).
  std::vector<double> best_cost_per_iteration;
  // Planners that improve a solution over time (the sampling planners): each improvement, when
  // it happened (ms into the search), at which iteration, and the best cost from then on.
  struct CostImprovement {
    double time_ms = 0.0;
    std::int64_t iteration = 0;
    double cost_m = 0.0;
  };
  std::vector<CostImprovement> cost_progress;
  // When the first solution was found, ms into the search; empty unless found.
  std::optional<double> first_solution_ms;
  std::optional<std::uint64_t> seed;  // randomised planners: the seed they drew from
  double setup_ms = 0.0;              // the planner's own set-up on the grid (A*'s move masks, the
                                      // potential field's distance transform)
  double time_ms = 0.0;               // the search

  bool found() const { return status == PlannerStatus::kFound; }
};

// The one calling shape of every planner (OMPL's Planner::solve). A planner holds only its
// options, so solve() is const and one planner may serve several threads.
class Planner {
 public:
  virtual ~Planner() = default;

  // The contract's name (its row of the planner tables, planning/planner_table.h).
  virtual std::string_view name() const = 0;
  // False for a planner whose search does not read the grid: it solves problems without one too.
  virtual bool needsGrid() const { return true; }
  // Never throws for an outcome: ends outside or blocked, no path, a stuck descent and a search
  // that `stop` ended (kStopped) are statuses. Throws std::invalid_argument for options out of
  // range, and for a problem without a grid given to a planner that needs one. The default
  // condition never stops: the search then runs to its own end.
  virtual PlannerResult solve(const PlanningProblem& problem,
                              const PlannerTermination& stop = PlannerTermination()) const = 0;
};

}  // namespace uavsim::planning
