#include "sim/mission_planner.h"

#include <chrono>
#include <stdexcept>

#include "planning/ant_colony.h"
#include "planning/apf_descent.h"
#include "planning/astar.h"
#include "planning/line_of_sight.h"
#include "sim/scenario/load_error.h"
#include "sim/sensors/random_streams.h"
#include "sim/world_grid.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

planning::AStarOptions astarOptions(const AstarParams& p) {
  planning::AStarOptions o;
  o.connectivity = static_cast<planning::Connectivity>(p.connectivity);
  o.heuristic = p.heuristic == Heuristic::kOctile ? planning::Heuristic::kOctile
                                                  : planning::Heuristic::kEuclidean;
  return o;
}

planning::PotentialFieldOptions fieldOptions(const ApfAcoParams& p) {
  planning::PotentialFieldOptions o;
  o.repulsion_radius_m = p.repulsion_radius_m;
  o.heuristic = p.field_heuristic == FieldHeuristic::kIntent ? planning::FieldHeuristic::kIntent
                                                             : planning::FieldHeuristic::kLiteral;
  return o;
}

planning::AntColonyOptions colonyOptions(const ApfAcoParams& p, bool use_field) {
  planning::AntColonyOptions o;
  o.ants = p.ants;
  o.iterations = p.iterations;
  o.stall_iterations = p.stall_iterations;
  o.alpha = p.alpha;
  o.beta = p.beta;
  o.gamma = use_field ? p.gamma : 0.0;  // aco: the same colony without the fields
  o.rho = p.rho;
  o.q = p.q;
  o.omega = p.omega;
  o.field = fieldOptions(p);
  return o;
}

const char* plannerName(PlannerType t) {
  switch (t) {
    case PlannerType::kAstar:
      return "astar";
    case PlannerType::kApfAco:
      return "apf_aco";
    case PlannerType::kAco:
      return "aco";
    case PlannerType::kApf:
      return "apf";
    case PlannerType::kStraight:
      return "straight";
  }
  return "unknown";
}

// The start and goal cells, or the status that says why there are none.
struct Ends {
  planning::PlannerStatus status = planning::PlannerStatus::kFound;
  Eigen::Vector3i start, goal;
};
Ends endsOf(const planning::GridGeometry& g, const Eigen::Vector3d& start_W,
            const Eigen::Vector3d& goal_W) {
  Ends e;
  const auto start = g.cellContaining(start_W);
  const auto goal = g.cellContaining(goal_W);
  if (!start) {
    e.status = planning::PlannerStatus::kStartOutside;
  } else if (!goal) {
    e.status = planning::PlannerStatus::kGoalOutside;
  } else {
    e.start = *start;
    e.goal = *goal;
  }
  return e;
}

// Samples of the curve for plan.json: each span's ends and three points between.
std::vector<Eigen::Vector3d> sampleCurve(const planning::UniformCubicBspline& c) {
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < c.spanCount(); ++k) {
    for (int i = 0; i < 4; ++i) out.push_back(c.evaluateSpan(k, i / 4.0));
  }
  out.push_back(c.evaluate(c.spanCount()));
  return out;
}

planning::BsplineTrajectoryOptions referenceOptions(const Scenario& s) {
  planning::BsplineTrajectoryOptions o;
  o.limits = {s.trajectory.max_speed_mps, s.trajectory.max_accel_mps2, s.trajectory.max_jerk_mps3};
  o.initial_yaw_rad = 0.0;  // the flight starts at identity attitude
  return o;
}

// The reference of a found plan, and the length it flies.
void buildReference(const Scenario& s, const planning::DistanceField* clearance,
                    MissionPlan& plan) {
  const planning::SpeedLimits limits{s.trajectory.max_speed_mps, s.trajectory.max_accel_mps2,
                                     s.trajectory.max_jerk_mps3};
  if (s.trajectory.smoothing == Smoothing::kNone) {
    plan.reference.emplace<planning::PolylineTrajectory>(plan.path_W, limits, 0.0);
    plan.path_length_m = polylineLength(plan.path_W);
    return;
  }
  planning::UniformCubicBspline curve = planning::UniformCubicBspline::clamped(plan.path_W);
  if (clearance != nullptr) {
    plan.smoothing = planning::smoothPath(plan.path_W, *clearance);
    curve = plan.smoothing->curve;
  }
  plan.smoothed_W = sampleCurve(curve);
  const auto& reference =
      plan.reference.emplace<planning::BsplineTrajectory>(std::move(curve), referenceOptions(s));
  plan.path_length_m = reference.length_m();
}

}  // namespace

const planning::Trajectory& MissionPlan::trajectory() const {
  if (const auto* p = std::get_if<planning::PolylineTrajectory>(&reference)) return *p;
  if (const auto* b = std::get_if<planning::BsplineTrajectory>(&reference)) return *b;
  throw std::logic_error("MissionPlan::trajectory: the plan has no reference (no path found)");
}

Eigen::Vector3d missionGoal(const Scenario& s) {
  switch (s.mission.type) {
    case MissionType::kLand:
      return s.mission.approach_W;
    case MissionType::kInspectLine:
      return s.mission.track_W.empty() ? s.mission.goal_W : s.mission.track_W.front();
    case MissionType::kGoto:
      break;
  }
  return s.mission.goal_W;
}

namespace {

// An inspection flies on from the planner's goal along the pass.
void appendInspectionPass(const Scenario& s, MissionPlan& plan) {
  if (s.mission.type != MissionType::kInspectLine || s.mission.track_W.size() < 2) return;
  plan.path_W.insert(plan.path_W.end(), s.mission.track_W.begin() + 1, s.mission.track_W.end());
}

}  // namespace

MissionPlan planMission(const Scenario& s) {
  MissionPlan plan;
  plan.planner = plannerName(s.planner.type);
  const Eigen::Vector3d start_W = s.mission.start_W;
  const Eigen::Vector3d goal_W = missionGoal(s);
  if (s.planner.type == PlannerType::kStraight) {
    const auto t0 = Clock::now();
    plan.status = planning::PlannerStatus::kFound;
    plan.path_W = {start_W, goal_W};
    plan.time_ms = millisecondsSince(t0);
    appendInspectionPass(s, plan);
    buildReference(s, nullptr, plan);
    return plan;
  }
  const auto t_grid = Clock::now();
  const WorldGrid grid = buildWorldGrid(s.world, s.planner.resolution_m,
                                        s.planner.safety_radius_m + s.vehicle.collision_radius_m);
  const planning::GridGeometry& g = grid.blocked.geometry();
  plan.grid = g;
  const Ends ends = endsOf(g, start_W, goal_W);

  std::vector<Eigen::Vector3i> cells;
  switch (s.planner.type) {
    case PlannerType::kAstar: {
      planning::AStar astar(grid.blocked, astarOptions(s.planner.astar));
      plan.grid_ms = millisecondsSince(t_grid);
      const planning::AStarResult r = astar.planWorld(start_W, goal_W);
      plan.status = r.status;
      plan.nodes_expanded = r.nodes_expanded;
      plan.time_ms = r.time_ms;
      cells = r.path;
      break;
    }
    case PlannerType::kApfAco:
    case PlannerType::kAco: {
      const planning::AntColony colony(
          grid.blocked, colonyOptions(s.planner.apf_aco, s.planner.type == PlannerType::kApfAco));
      plan.grid_ms = millisecondsSince(t_grid);
      plan.planner_seed = streamSeed(s.sim.seed, "planner");
      if (ends.status != planning::PlannerStatus::kFound) {
        plan.status = ends.status;
        break;
      }
      const planning::AntColonyResult r = colony.plan(ends.start, ends.goal, *plan.planner_seed);
      plan.status = r.status;
      plan.nodes_expanded = r.ant_steps;
      plan.iterations = r.best_iteration;
      plan.best_cost_per_iteration = r.best_cost_per_iteration;
      plan.time_ms = r.time_ms;
      cells = r.path;
      break;
    }
    case PlannerType::kApf: {
      const planning::PotentialField field(grid.blocked, fieldOptions(s.planner.apf_aco));
      plan.grid_ms = millisecondsSince(t_grid);
      if (ends.status != planning::PlannerStatus::kFound) {
        plan.status = ends.status;
        break;
      }
      const planning::ApfResult r = planning::planApfDescent(field, ends.start, ends.goal);
      plan.status = r.status;
      plan.nodes_expanded = static_cast<std::int64_t>(r.path.size());
      plan.time_ms = r.time_ms;
      if (r.found()) cells = r.path;
      break;
    }
    case PlannerType::kStraight:
      break;
  }
  if (!plan.found()) return plan;
  plan.grid_path_W = planning::cellCenters_W(g, cells);
  const std::vector<Eigen::Vector3i> shortcut = planning::shortcutPath(grid.blocked, cells);
  // Fly from the exact start to the exact goal through the shortcut's interior corners.
  plan.path_W = planning::cellCenters_W(g, shortcut);
  plan.path_W.front() = start_W;
  plan.path_W.back() = goal_W;
  if (plan.path_W.size() == 1) plan.path_W.push_back(goal_W);
  appendInspectionPass(s, plan);
  buildReference(s, &grid.distance, plan);
  return plan;
}

}  // namespace uavsim::sim
