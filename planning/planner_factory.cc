#include "planning/planner_factory.h"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

#include "planning/apf_descent.h"
#include "planning/line_of_sight.h"
#include "planning/potential_field.h"

namespace uavsim::planning {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

const OccupancyGrid& gridOf(const Planner& planner, const PlanningProblem& problem) {
  if (problem.blocked() == nullptr) {
    throw std::invalid_argument(std::string(planner.name()) +
                                ": the planning problem has no grid, and this planner needs one");
  }
  return *problem.blocked();
}

// The world path of a found grid path.
void setCells(const OccupancyGrid& grid, std::vector<Eigen::Vector3i> cells,
              PlannerResult& result) {
  result.path = std::move(cells);
  result.path_W = cellCenters_W(grid.geometry(), result.path);
}

class AStarPlanner final : public Planner {
 public:
  explicit AStarPlanner(const AStarOptions& options) : options_(options) {}

  std::string_view name() const override { return "astar"; }

  PlannerResult solve(const PlanningProblem& problem) const override {
    const OccupancyGrid& grid = gridOf(*this, problem);
    PlannerResult result;
    const auto t0 = Clock::now();
    AStar astar(grid, options_);
    result.setup_ms = millisecondsSince(t0);
    AStarResult r = astar.plan(problem.start(), problem.goal());
    result.status = r.status;
    result.nodes_expanded = r.nodes_expanded;
    result.time_ms = r.time_ms;
    if (r.found()) {
      result.length_m = r.cost_m;
      result.cost_m = r.cost_m;
      setCells(grid, std::move(r.path), result);
    }
    return result;
  }

 private:
  AStarOptions options_;
};

class AntColonyPlanner final : public Planner {
 public:
  AntColonyPlanner(std::string_view name, const AntColonyOptions& options)
      : name_(name), options_(options) {}

  std::string_view name() const override { return name_; }

  PlannerResult solve(const PlanningProblem& problem) const override {
    const OccupancyGrid& grid = gridOf(*this, problem);
    PlannerResult result;
    const auto t0 = Clock::now();
    const AntColony colony(grid, options_);
    result.setup_ms = millisecondsSince(t0);
    result.seed = problem.seed();
    AntColonyResult r = colony.plan(problem.start(), problem.goal(), problem.seed());
    result.status = r.status;
    result.nodes_expanded = r.ant_steps;
    result.iterations = r.iterations;
    result.best_iteration = r.best_iteration;
    result.best_cost_per_iteration = std::move(r.best_cost_per_iteration);
    result.time_ms = r.time_ms;
    if (r.found()) {
      result.length_m = r.length_m;
      result.cost_m = r.cost;
      setCells(grid, std::move(r.path), result);
    }
    return result;
  }

 private:
  std::string_view name_;  // a literal of makePlanner()
  AntColonyOptions options_;
};

class ApfPlanner final : public Planner {
 public:
  explicit ApfPlanner(const PotentialFieldOptions& options) : options_(options) {}

  std::string_view name() const override { return "apf"; }

  PlannerResult solve(const PlanningProblem& problem) const override {
    const OccupancyGrid& grid = gridOf(*this, problem);
    PlannerResult result;
    const auto t0 = Clock::now();
    const PotentialField field(grid, options_);
    result.setup_ms = millisecondsSince(t0);
    ApfResult r = planApfDescent(field, problem.start(), problem.goal());
    result.status = r.status;
    result.nodes_expanded = static_cast<std::int64_t>(r.path.size());
    result.time_ms = r.time_ms;
    if (r.found()) {
      result.length_m = r.length_m;
      result.cost_m = r.length_m;
      setCells(grid, std::move(r.path), result);
    }
    return result;
  }

 private:
  PotentialFieldOptions options_;
};

class StraightPlanner final : public Planner {
 public:
  std::string_view name() const override { return "straight"; }
  bool needsGrid() const override { return false; }

  PlannerResult solve(const PlanningProblem& problem) const override {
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
                                     const AntColonyOptions& colony) {
  switch (type) {
    case PlannerType::kAstar:
      return std::make_unique<AStarPlanner>(astar);
    case PlannerType::kApfAco:
      return std::make_unique<AntColonyPlanner>("apf_aco", colony);
    case PlannerType::kAco: {
      AntColonyOptions plain = colony;
      plain.gamma = 0.0;  // the same colony without the fields
      return std::make_unique<AntColonyPlanner>("aco", plain);
    }
    case PlannerType::kApf:
      return std::make_unique<ApfPlanner>(colony.field);
    case PlannerType::kStraight:
      return std::make_unique<StraightPlanner>();
    case PlannerType::kRrtStar:
    case PlannerType::kInformedRrtStar:
    case PlannerType::kBitStar:
    case PlannerType::kPrmStar:
    case PlannerType::kRrtConnect:
      throw std::invalid_argument(
          "makePlanner: the sampling planners need the world's geometry; build them with "
          "sim::makeSamplingPlanner");
  }
  throw std::invalid_argument("makePlanner: unknown planner type " +
                              std::to_string(static_cast<int>(type)));
}

}  // namespace uavsim::planning
