#include "planning/apf_descent.h"

#include <bit>
#include <chrono>
#include <unordered_set>

#include "planning/grid_moves.h"

namespace uavsim::planning {

ApfResult planApfDescent(const PotentialField& field, const Eigen::Vector3i& start,
                         const Eigen::Vector3i& goal, const PlannerTermination& stop) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ApfResult result;
  const auto finish = [&](PlannerStatus status) {
    result.status = status;
    if (status == PlannerStatus::kFound) {
      result.length_m = 0.0;
      for (size_t i = 1; i < result.path.size(); ++i) {
        result.length_m += (result.path[i] - result.path[i - 1]).cast<double>().norm() *
                           field.grid().resolution_m();
      }
    }
    result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return result;
  };
  const OccupancyGrid& grid = field.grid();
  if (!grid.contains(start)) return finish(PlannerStatus::kStartOutside);
  if (!grid.contains(goal)) return finish(PlannerStatus::kGoalOutside);
  if (grid.occupied(start)) return finish(PlannerStatus::kStartBlocked);
  if (grid.occupied(goal)) return finish(PlannerStatus::kGoalBlocked);

  const auto& moves = gridMoves();
  std::unordered_set<int64_t> visited;
  Eigen::Vector3i a = start;
  result.path.push_back(a);
  visited.insert(grid.geometry().flatIndex(a));
  const bool may_stop = stop.canStop();
  while (a != goal) {
    if (may_stop && result.path.size() % PlannerTermination::kCheckEvery == 1 && stop.stopped()) {
      result.path.clear();
      return finish(PlannerStatus::kStopped);
    }
    struct Option {
      Eigen::Vector3i cell;
      int md;
      double repulsion;
    };
    std::vector<Option> options;
    bool goal_next = false;
    for (uint32_t legal = legalMoves(grid, a); legal != 0; legal &= legal - 1) {
      const Eigen::Vector3i b = a + moves[std::countr_zero(legal)].offset;
      if (b == goal) {
        goal_next = true;
        break;
      }
      if (visited.count(grid.geometry().flatIndex(b)) != 0) continue;
      const double r = field.repulsion(b);
      if (!std::isfinite(r)) continue;
      options.push_back({b, PotentialField::manhattan(b, goal), r});
    }
    if (goal_next) {
      result.path.push_back(goal);
      break;
    }
    if (options.empty()) return finish(PlannerStatus::kLocalMinimum);
    int best_md = options.front().md;
    for (const Option& o : options) best_md = std::min(best_md, o.md);
    double here =
        field.heuristic(PotentialField::attraction(PotentialField::manhattan(a, goal), best_md),
                        field.repulsion(a));
    const Option* next = nullptr;
    for (const Option& o : options) {
      const double phi = field.heuristic(PotentialField::attraction(o.md, best_md), o.repulsion);
      if (phi > here) {
        here = phi;
        next = &o;
      }
    }
    if (next == nullptr) return finish(PlannerStatus::kLocalMinimum);
    a = next->cell;
    visited.insert(grid.geometry().flatIndex(a));
    result.path.push_back(a);
  }
  return finish(PlannerStatus::kFound);
}

}  // namespace uavsim::planning
