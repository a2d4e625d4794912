#include "sim/sampling/sampling_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "sim/sampling/exact_motion.h"

namespace uavsim::sim {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

// OMPL's goal region: the states within this of goal_W.
constexpr double kGoalTolerance_m = 1e-9;

double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Eigen::Vector3d toEigen(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2]};
}

class ExactStateValidity final : public ob::StateValidityChecker {
 public:
  ExactStateValidity(ob::SpaceInformation* si, const ExactMotionChecker& checker)
      : ob::StateValidityChecker(si), checker_(checker) {}
  bool isValid(const ob::State* s) const override { return checker_.isValid(toEigen(s)); }
  double clearance(const ob::State* s) const override { return checker_.clearance_m(toEigen(s)); }

 private:
  const ExactMotionChecker& checker_;
};

class ExactMotionValidator final : public ob::MotionValidator {
 public:
  ExactMotionValidator(ob::SpaceInformation* si, const ExactMotionChecker& checker)
      : ob::MotionValidator(si), checker_(checker) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return count(checker_.isMotionValid(toEigen(s1), toEigen(s2)));
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    double fraction = 0.0;
    const bool valid = checker_.isMotionValid(toEigen(s1), toEigen(s2), &fraction);
    if (!valid) {
      if (last_valid.first != nullptr) {
        si_->getStateSpace()->interpolate(s1, s2, fraction, last_valid.first);
      }
      last_valid.second = fraction;
    }
    return count(valid);
  }

 private:
  bool count(bool valid) const {
    if (valid) {
      ++valid_;
    } else {
      ++invalid_;
    }
    return valid;
  }
  const ExactMotionChecker& checker_;
};

// length_clearance: the integral along the path of 1 + w / (1 + clearance), clearance in metres
// from the inflated sphere (0 where it touches). At least the length, so the length is an
// admissible heuristic and the informed planners keep their ellipsoid.
class LengthClearanceObjective final : public ob::StateCostIntegralObjective {
 public:
  LengthClearanceObjective(const ob::SpaceInformationPtr& si, const ExactMotionChecker& checker,
                           double weight)
      : ob::StateCostIntegralObjective(si, true), checker_(checker), weight_(weight) {
    description_ = "length plus clearance";
    setCostToGoHeuristic(&ob::goalRegionCostToGo);
  }
  ob::Cost stateCost(const ob::State* s) const override {
    const double c_m = std::max(0.0, checker_.clearance_m(toEigen(s)));
    return ob::Cost(1.0 + weight_ / (1.0 + c_m));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(si_->distance(s1, s2));
  }

 private:
  const ExactMotionChecker& checker_;
  double weight_;
};

ob::PlannerPtr makeOmplPlanner(planning::PlannerType type, const ob::SpaceInformationPtr& si,
                               const SamplingOptions& o) {
  switch (type) {
    case planning::PlannerType::kRrtStar:
    case planning::PlannerType::kInformedRrtStar: {
      std::shared_ptr<og::RRTstar> p = type == planning::PlannerType::kRrtStar
                                           ? std::make_shared<og::RRTstar>(si)
                                           : std::make_shared<og::InformedRRTstar>(si);
      if (o.range_m > 0.0) p->setRange(o.range_m);
      p->setGoalBias(o.goal_bias);
      return p;
    }
    case planning::PlannerType::kBitStar:
      return std::make_shared<og::BITstar>(si);
    case planning::PlannerType::kPrmStar:
      return std::make_shared<og::PRMstar>(si);
    case planning::PlannerType::kRrtConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      if (o.range_m > 0.0) p->setRange(o.range_m);
      return p;
    }
    default:
      break;
  }
  throw std::invalid_argument("makeSamplingPlanner: not a sampling planner type");
}

// The cheapest start-goal path in a planner's graph (Dijkstra), by the objective's motion
// costs: PRM*'s answer (the path its own solve() would look for in the same roadmap).
std::vector<Eigen::Vector3d> cheapestGraphPath(const ob::PlannerData& data,
                                               const ob::OptimizationObjective& objective) {
  if (data.numStartVertices() == 0 || data.numGoalVertices() == 0) return {};
  const unsigned start = data.getStartIndex(0);
  const unsigned n = data.numVertices();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<unsigned> previous(n, n);
  using Entry = std::pair<double, unsigned>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[start] = 0.0;
  open.push({0.0, start});
  std::vector<unsigned> out;
  while (!open.empty()) {
    const auto [c, v] = open.top();
    open.pop();
    if (c > cost[v]) continue;
    out.clear();
    data.getEdges(v, out);
    for (const unsigned u : out) {
      const double next =
          c +
          objective.motionCost(data.getVertex(v).getState(), data.getVertex(u).getState()).value();
      if (next < cost[u]) {
        cost[u] = next;
        previous[u] = v;
        open.push({next, u});
      }
    }
  }
  unsigned best_goal = n;
  for (unsigned k = 0; k < data.numGoalVertices(); ++k) {
    const unsigned g = data.getGoalIndex(k);
    if (cost[g] < std::numeric_limits<double>::infinity() &&
        (best_goal == n || cost[g] < cost[best_goal])) {
      best_goal = g;
    }
  }
  if (best_goal == n) return {};
  std::vector<Eigen::Vector3d> path;
  for (unsigned v = best_goal; v != n; v = previous[v]) {
    path.push_back(toEigen(data.getVertex(v).getState()));
  }
  return {path.rbegin(), path.rend()};
}

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

// OMPL draws every generator's seed from one process-wide sequence; see the header.
std::mutex& omplMutex() {
  static std::mutex m;
  return m;
}

class SamplingPlanner final : public planning::Planner {
 public:
  SamplingPlanner(planning::PlannerType type, const SamplingOptions& options,
                  const ClearanceMonitor::Geometry& geometry, const Bounds& bounds,
                  double inflation_m)
      : type_(type),
        info_(plannerInfo(type)),
        options_(options),
        geometry_(geometry),
        bounds_(bounds),
        inflation_m_(inflation_m) {}

  std::string_view name() const override { return info_.name; }
  bool needsGrid() const override { return info_.needs_grid; }

  planning::PlannerResult solve(const planning::PlanningProblem& problem,
                                const planning::PlannerTermination& stop) const override {
    const ExactMotionChecker checker(geometry_, inflation_m_, bounds_,
                                     options_.motion_resolution_m);
    planning::PlannerResult result;
    result.seed = problem.seed();
    if (!checker.isValid(problem.start_W())) {
      result.status = planning::PlannerStatus::kStartBlocked;
      return result;
    }
    if (!checker.isValid(problem.goal_W())) {
      result.status = planning::PlannerStatus::kGoalBlocked;
      return result;
    }
    // The start already in the goal region: the trivial path, without OMPL (whose RRT* and
    // Informed RRT* end such a search with no solution). As A* returns the one cell for
    // start == goal, which the mission planner flies as [start, goal].
    if ((problem.goal_W() - problem.start_W()).norm() <= kGoalTolerance_m &&
        checker.isMotionValid(problem.start_W(), problem.goal_W())) {
      const auto t0 = Clock::now();
      result.status = planning::PlannerStatus::kFound;
      result.path_W = {problem.start_W(), problem.goal_W()};
      result.length_m = polylineLength(result.path_W);
      result.cost_m = result.length_m;  // at most 1e-9 m: its cost is taken as its length
      result.nodes_expanded = 0;
      result.iterations = 0;
      result.time_ms = millisecondsSince(t0);
      result.first_solution_ms = result.time_ms;
      result.cost_progress.push_back({result.time_ms, 0, result.cost_m});
      return result;
    }
    // `stop` joins the budget and the time limit in OMPL's condition: a search it ends returns the
    // best path found before it, as one ended by the time limit does.
    const bool may_stop = stop.canStop();
    std::atomic<bool> stopped{may_stop && stop.stopped()};
    if (stopped) {
      result.status = planning::PlannerStatus::kStopped;
      return result;
    }
    std::lock_guard<std::mutex> lock(omplMutex());
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::uint64_t seed = problem.seed();
    const auto seed32 = static_cast<std::uint_fast32_t>((seed ^ (seed >> 32)) & 0xffffffffu);
    ompl::RNG::setSeed(seed32 == 0 ? 1 : seed32);

    const auto t_setup = Clock::now();
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds limits(3);
    for (int i = 0; i < 3; ++i) {
      limits.setLow(i, bounds_.min_W[i]);
      limits.setHigh(i, bounds_.max_W[i]);
    }
    space->setBounds(limits);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ExactStateValidity>(si.get(), checker));
    si->setMotionValidator(std::make_shared<ExactMotionValidator>(si.get(), checker));
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
    for (int i = 0; i < 3; ++i) {
      start[i] = problem.start_W()[i];
      goal[i] = problem.goal_W()[i];
    }
    pdef->setStartAndGoalStates(start, goal, kGoalTolerance_m);
    ob::OptimizationObjectivePtr objective;
    if (options_.objective == SamplingObjective::kLengthClearance) {
      objective =
          std::make_shared<LengthClearanceObjective>(si, checker, options_.clearance_weight);
    } else {
      objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    }
    pdef->setOptimizationObjective(objective);

    // The budget counts the planner's own loop (the thread that called solve); PRM*'s
    // solution-polling thread only reads it.
    const std::thread::id owner = std::this_thread::get_id();
    std::atomic<std::int64_t> done{0};
    Clock::time_point t0 = Clock::now();
    const auto deadline = [&] { return millisecondsSince(t0) >= 1000.0 * options_.time_limit_s; };
    const ob::PlannerTerminationCondition ptc([&] {
      const bool spent = options_.iterations > 0 && done.load() >= options_.iterations;
      if (spent || deadline()) return true;
      if (may_stop && stop.stopped()) {
        stopped = true;
        return true;
      }
      if (std::this_thread::get_id() == owner) done.fetch_add(1);
      return false;
    });
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
          const double t_ms = millisecondsSince(t0);
          if (!result.first_solution_ms) result.first_solution_ms = t_ms;
          result.cost_progress.push_back({t_ms, done.load(), cost.value()});
        });

    const ob::PlannerPtr planner = makeOmplPlanner(type_, si, options_);
    planner->setProblemDefinition(pdef);
    planner->setup();
    result.setup_ms = millisecondsSince(t_setup);
    t0 = Clock::now();
    if (type_ == planning::PlannerType::kPrmStar) {
      // PRM*'s solve() alternates growing and expanding its roadmap on a wall clock and answers
      // from a polling thread: a solve that ends at once only adds the start and the goal, and
      // growing on the budget alone keeps the roadmap a function of the seed.
      planner->solve(ob::PlannerTerminationCondition([] { return true; }));
      static_cast<og::PRM&>(*planner).growRoadmap(ptc);
    } else {
      planner->solve(ptc);
    }
    result.time_ms = millisecondsSince(t0);
    result.iterations = static_cast<int>(done.load());

    ob::PlannerData data(si);
    planner->getPlannerData(data);
    result.nodes_expanded = static_cast<std::int64_t>(data.numVertices());
    if (type_ == planning::PlannerType::kPrmStar) {
      result.path_W = cheapestGraphPath(data, *objective);
    } else if (pdef->hasExactSolution()) {
      const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
      for (std::size_t i = 0; i < path->getStateCount(); ++i) {
        result.path_W.push_back(toEigen(path->getState(i)));
      }
    }
    if (result.path_W.size() < 2) {
      result.path_W.clear();
      result.status =
          stopped ? planning::PlannerStatus::kStopped : planning::PlannerStatus::kNoPath;
      result.cost_progress.clear();
      result.first_solution_ms.reset();
      return result;
    }
    result.status = planning::PlannerStatus::kFound;
    result.length_m = polylineLength(result.path_W);
    double cost = 0.0;
    for (std::size_t i = 1; i < result.path_W.size(); ++i) {
      ob::ScopedState<ob::RealVectorStateSpace> a(space), b(space);
      for (int k = 0; k < 3; ++k) {
        a[k] = result.path_W[i - 1][k];
        b[k] = result.path_W[i][k];
      }
      cost += objective->motionCost(a.get(), b.get()).value();
    }
    result.cost_m = cost;
    // RRT-Connect and PRM* report their one solution at the end.
    if (result.cost_progress.empty()) {
      result.first_solution_ms = result.time_ms;
      result.cost_progress.push_back({result.time_ms, done.load(), cost});
    }
    return result;
  }

 private:
  planning::PlannerType type_;
  const planning::PlannerInfo& info_;  // its row of kSamplingPlanners
  SamplingOptions options_;
  const ClearanceMonitor::Geometry& geometry_;
  Bounds bounds_;
  double inflation_m_;
};

}  // namespace

std::unique_ptr<planning::Planner> makeSamplingPlanner(planning::PlannerType type,
                                                       const SamplingOptions& options,
                                                       const ClearanceMonitor::Geometry& geometry,
                                                       const Bounds& bounds, double inflation_m) {
  if (planning::findPlanner(kSamplingPlanners, type) == nullptr) {
    throw std::invalid_argument("makeSamplingPlanner: not a sampling planner type");
  }
  return std::make_unique<SamplingPlanner>(type, options, geometry, bounds, inflation_m);
}

}  // namespace uavsim::sim
