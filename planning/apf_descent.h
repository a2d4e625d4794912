#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "planning/planner_status.h"
#include "planning/planner_termination.h"
#include "planning/potential_field.h"

namespace uavsim::planning {

struct ApfResult {
  PlannerStatus status = PlannerStatus::kNoPath;
  // Cells visited from the start; the whole descent, also when it is stuck (for plots), but
  // found() only when it ends on the goal.
  std::vector<Eigen::Vector3i> path;
  double length_m = std::numeric_limits<double>::infinity();  // of path, when found
  double time_ms = 0.0;

  bool found() const { return status == PlannerStatus::kFound; }
};

// The pure artificial-potential-field baseline (`apf`): steepest ascent of the field heuristic
// Phi of `field` (the attraction and repulsion combined, as the ant colony uses them), on the
// same 26-connected graph with the A* rule. From the current cell a it steps onto the goal when
// that is a legal move; else to the legal, unvisited, not prohibited neighbour with the largest
// Phi_ab (the first in gridMoves() order on ties), provided that beats a's own value Phi_a
// (computed with the same best-step term). When no neighbour beats it the descent is stuck:
// status kLocalMinimum. Cells are never revisited, so it ends in at most one step per cell;
// `stop` is looked at every PlannerTermination::kCheckEvery steps (kStopped).
ApfResult planApfDescent(const PotentialField& field, const Eigen::Vector3i& start,
                         const Eigen::Vector3i& goal,
                         const PlannerTermination& stop = PlannerTermination());

}  // namespace uavsim::planning
