#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "planning/ant_colony_options.h"
#include "planning/occupancy_grid.h"
#include "planning/planner_status.h"
#include "planning/planner_termination.h"
#include "planning/potential_field.h"

namespace uavsim::planning {

struct AntColonyResult {
  PlannerStatus status = PlannerStatus::kNoPath;
  std::vector<Eigen::Vector3i> path;  // the best ant's cells, start to goal; empty unless found
  double length_m = std::numeric_limits<double>::infinity();     // L of the best
  double clearance_m = std::numeric_limits<double>::infinity();  // C of the best
  double cost = std::numeric_limits<double>::infinity();  // L + omega / C, what the colony ranks
  int iterations = 0;                                     // iterations run
  int best_iteration = 0;  // 1-based iteration in which the final best was found; 0 if none
  // After each iteration, the best cost found so far (+infinity until an ant arrives).
  std::vector<double> best_cost_per_iteration;
  int64_t ant_steps = 0;     // cells entered by all ants (forward moves)
  int64_t ants_arrived = 0;  // ants that reached the goal
  double time_ms = 0.0;

  bool found() const { return status == PlannerStatus::kFound; }
};

// The potential-field ant colony on a planner's (inflated) grid, 26-connected with the A* rule
// (no corner cutting). Each ant walks from the start without revisiting a cell: at cell a it
// steps onto the goal when the goal is a legal move, else to an unvisited legal neighbour b
// drawn with probability proportional to tau_ab^alpha eta_b^beta Phi_ab^gamma (neighbours that
// the repulsive field prohibits are excluded when gamma > 0). At a dead end (no unvisited legal
// neighbour) it backtracks one cell, which stays visited, so an ant is a randomised depth-first
// search and its path (the cells on its stack) is simple. It gives up after max_steps moves.
//
// Pheromone lives on directed edges (cell, move) in a hash map holding only edges that received
// a deposit; every other edge has the initial value tau0 = Q / (rho L0), L0 the octile distance
// from start to goal (the steady state of an edge that one ant of length L0 uses every
// iteration). Evaporation multiplies one global scale by (1 - rho) instead of touching every
// edge. After each iteration every arrived ant k deposits Q / (L_k + omega / C_k) on its edges
// (L_k in metres, C_k the smallest distance of its cells to a blocked cell), and the global
// best deposits elitist_weight times its own. The colony stops when the best cost has not
// improved for stall_iterations or after `iterations`.
//
// Deterministic for a seed: one std::mt19937_64 stream, doubles made from its raw 53 high bits.
// Keeps a reference to `grid`, which must outlive the colony.
class AntColony {
 public:
  // Throws InvalidValue for options out of range (options.validate()).
  AntColony(const OccupancyGrid& grid, const AntColonyOptions& options = {});

  const PotentialField& field() const { return field_; }
  const AntColonyOptions& options() const { return options_; }

  // Outside and blocked ends are statuses (start checked before goal), as for AStar; an empty
  // colony result (no ant arrived) is kNoPath. `stop` is looked at before each iteration: one it
  // ends returns the best path found so far, or kStopped before any ant arrived.
  AntColonyResult plan(const Eigen::Vector3i& start, const Eigen::Vector3i& goal, uint64_t seed,
                       const PlannerTermination& stop = PlannerTermination()) const;

 private:
  const OccupancyGrid& grid_;
  AntColonyOptions options_;
  PotentialField field_;
};

}  // namespace uavsim::planning
