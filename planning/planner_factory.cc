#include "planning/planner_factory.h"

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "planning/apf_descent.h"
#include "planning/jump_point_search.h"
#include "planning/line_of_sight.h"
#include "planning/potential_field.h"

namespace uavsim::planning {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void requireGrid(const Planner& planner, const PlanningProblem& problem) {
  if (!problem.hasGrid()) {
    throw std::invalid_argument(std::string(planner.name()) +
                                ": the planning problem has no grid, and this planner needs one");
  }
}

// The problem's dense grid, or one made of its brick grid (kept in `made`).
const OccupancyGrid& gridOf(const Planner& planner, const PlanningProblem& problem,
                            std::optional<OccupancyGrid>& made) {
  requireGrid(planner, problem);
  if (problem.blocked() != nullptr) return *problem.blocked();
  made.emplace(problem.bricks()->toOccupancyGrid());
  return *made;
}

// The world path of a found grid path.
void setCells(const GridGeometry& geometry, std::vector<Eigen::Vector3i> cells,
              PlannerResult& result) {
  result.path = std::move(cells);
  result.path_W = cellCenters_W(geometry, result.path);
}

// A planner whose name and needs are its row of kPlanningPlanners.
class TablePlanner : public Planner {
 public:
  explicit TablePlanner(PlannerType type) : info_(*findPlanner(kPlanningPlanners, type)) {}

  std::string_view name() const override { return info_.name; }
  bool needsGrid() const override { return info_.needs_grid; }

 private:
  const PlannerInfo& info_;
};

class AStarPlanner final : public TablePlanner {
 public:
  AStarPlanner(const AStarOptions& options, GridSearch search)
      : TablePlanner(PlannerType::kAstar), options_(options), search_(search) {}

  PlannerResult solve(const PlanningProblem& problem,
                      const PlannerTermination& stop) const override {
    requireGrid(*this, problem);
    PlannerResult result;
    const auto t0 = Clock::now();
    AStarResult r;
    if (search_ == GridSearch::kJumpPoint && options_.connectivity == Connectivity::k26) {
      std::optional<BrickGrid> made;  // a dense grid's bricks, computed where the search goes
      const BrickGrid& bricks =
          problem.bricks() != nullptr ? *problem.bricks() : made.emplace(*problem.blocked());
      JumpPointSearch jps(bricks, options_);
      result.setup_ms = millisecondsSince(t0);
      r = jps.plan(problem.start(), problem.goal(), stop);
    } else {
      std::optional<OccupancyGrid> made;
      AStar astar(gridOf(*this, problem, made), options_);
      result.setup_ms = millisecondsSince(t0);
      r = astar.plan(problem.start(), problem.goal(), stop);
    }
    result.status = r.status;
    result.nodes_expanded = r.nodes_expanded;
    result.time_ms = r.time_ms;
    if (r.found()) {
      result.length_m = r.cost_m;
      result.cost_m = r.cost_m;
      setCells(problem.geometry(), std::move(r.path), result);
    }
    return result;
  }

 private:
  AStarOptions options_;
  GridSearch search_;
};

class AntColonyPlanner final : public TablePlanner {
 public:
  AntColonyPlanner(PlannerType type, const AntColonyOptions& options)
      : TablePlanner(type), options_(options) {}

  PlannerResult solve(const PlanningProblem& problem,
                      const PlannerTermination& stop) const override {
    std::optional<OccupancyGrid> made;
    const OccupancyGrid& grid = gridOf(*this, problem, made);
    PlannerResult result;
    const auto t0 = Clock::now();
    const AntColony colony(grid, options_);
    result.setup_ms = millisecondsSince(t0);
    result.seed = problem.seed();
    AntColonyResult r = colony.plan(problem.start(), problem.goal(), problem.seed(), stop);
    result.status = r.status;
    result.nodes_expanded = r.ant_steps;
    result.iterations = r.iterations;
    result.best_iteration = r.best_iteration;
    result.best_cost_per_iteration = std::move(r.best_cost_per_iteration);
    result.time_ms = r.time_ms;
    if (r.found()) {
      result.length_m = r.length_m;
      result.cost_m = r.cost;
      setCells(grid.geometry(), std::move(r.path), result);
    }
    return result;
  }

 private:
  AntColonyOptions options_;
};

class ApfPlanner final : public TablePlanner {
 public:
  explicit ApfPlanner(const PotentialFieldOptions& options)
      : TablePlanner(PlannerType::kApf), options_(options) {}

  PlannerResult solve(const PlanningProblem& problem,
                      const PlannerTermination& stop) const override {
    std::optional<OccupancyGrid> made;
    const OccupancyGrid& grid = gridOf(*this, problem, made);
    PlannerResult result;
    const auto t0 = Clock::now();
    const PotentialField field(grid, options_);
    result.setup_ms = millisecondsSince(t0);
    ApfResult r = planApfDescent(field, problem.start(), problem.goal(), stop);
    result.status = r.status;
    result.nodes_expanded = static_cast<std::int64_t>(r.path.size());
    result.time_ms = r.time_ms;
    if (r.found()) {
      result.length_m = r.length_m;
      result.cost_m = r.length_m;
      setCells(grid.geometry(), std::move(r.path), result);
    }
    return result;
  }

 private:
  PotentialFieldOptions options_;
};

class StraightPlanner final : public TablePlanner {
 public:
  StraightPlanner() : TablePlanner(PlannerType::kStraight) {}

  PlannerResult solve(const PlanningProblem& problem,
                      const PlannerTermination& /*stop*/) const override {
    const auto t0 = Clock::now();
    PlannerResult result;
    result.status = PlannerStatus::kFound;
    result.path_W = {problem.start_W(), problem.goal_W()};
    result.length_m = (problem.goal_W() - problem.start_W()).norm();
    result.cost_m = result.length_m;
    result.time_ms = millisecondsSince(t0);
    return result;
  }
};

}  // namespace

std::unique_ptr<Planner> makePlanner(PlannerType type, const AStarOptions& astar,
                                     const AntColonyOptions& colony, GridSearch search) {
  switch (type) {
    case PlannerType::kAstar:
      return std::make_unique<AStarPlanner>(astar, search);
    case PlannerType::kApfAco:
      return std::make_unique<AntColonyPlanner>(type, colony);
    case PlannerType::kAco: {
      AntColonyOptions plain = colony;
      plain.gamma = 0.0;  // the same colony without the fields
      return std::make_unique<AntColonyPlanner>(type, plain);
    }
    case PlannerType::kApf:
      return std::make_unique<ApfPlanner>(colony.field);
    case PlannerType::kStraight:
      return std::make_unique<StraightPlanner>();
    default:
      break;
  }
  if (findPlanner(kPlanningPlanners, type) == nullptr) {
    throw std::invalid_argument(
        "makePlanner: planning/ does not build this planner type (the sampling planners need the "
        "world's geometry: sim::makeSamplingPlanner builds them)");
  }
  throw std::invalid_argument("makePlanner: unknown planner type " +
                              std::to_string(static_cast<int>(type)));
}

}  // namespace uavsim::planning
