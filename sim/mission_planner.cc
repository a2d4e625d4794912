#include "sim/mission_planner.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "planning/fastest_smoothing.h"
#include "planning/line_of_sight.h"
#include "planning/planner_factory.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/sampling/exact_motion.h"
#include "sim/sampling/sampling_planner.h"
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

// Samples of the curve for plan.json: each span's ends and three points between.
std::vector<Eigen::Vector3d> sampleCurve(const planning::UniformCubicBspline& c) {
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < c.spanCount(); ++k) {
    for (int i = 0; i < 4; ++i) out.push_back(c.evaluateSpan(k, i / 4.0));
  }
  out.push_back(c.evaluate(c.spanCount()));
  return out;
}

planning::BsplineTrajectoryOptions referenceOptions(const Scenario& s, double initial_yaw_rad) {
  planning::BsplineTrajectoryOptions o;
  o.limits = {s.trajectory.max_speed_mps, s.trajectory.max_accel_mps2, s.trajectory.max_jerk_mps3};
  o.initial_yaw_rad = initial_yaw_rad;
  return o;
}

// The reference of a found plan, and the length it flies.
void buildReference(const Scenario& s, const planning::DistanceField* clearance,
                    double initial_yaw_rad, bool may_blend_initial_yaw, MissionPlan& plan) {
  const planning::SpeedLimits limits{s.trajectory.max_speed_mps, s.trajectory.max_accel_mps2,
                                     s.trajectory.max_jerk_mps3};
  if (s.trajectory.smoothing == Smoothing::kNone) {
    plan.reference.emplace<planning::PolylineTrajectory>(plan.path_W, limits, initial_yaw_rad);
    plan.path_length_m = polylineLength(plan.path_W);
    return;
  }
  if (clearance == nullptr) {
    const auto& reference = plan.reference.emplace<planning::BsplineTrajectory>(
        planning::UniformCubicBspline::clamped(plan.path_W), referenceOptions(s, initial_yaw_rad));
    plan.smoothed_W = sampleCurve(reference.curve());
    plan.path_length_m = reference.length_m();
    return;
  }
  // Sharp corners become stops where a curve would be crawled (planning/fastest_smoothing.h).
  planning::FastestSmoothing smoothed = planning::fastestSmoothing(
      plan.path_W, *clearance, referenceOptions(s, initial_yaw_rad), {}, may_blend_initial_yaw);
  plan.smoothed_W = sampleCurve(smoothed.reference.curve());
  plan.path_length_m = smoothed.reference.length_m();
  plan.reference.emplace<planning::BsplineTrajectory>(std::move(smoothed.reference));
  plan.smoothing = std::move(smoothed.path);
}

// Where the vehicle's sphere on the reference first meets the exact geometry, in words, or
// empty. The reference is sampled every 10 ms (chords of at most max_speed x 10 ms, whose
// distance from the curve is below a micrometre at the accelerations flown), and no sample is
// queried within the clearance found at the last one queried: none there can be blocked.
std::string referenceContact(const planning::Trajectory& reference,
                             const ClearanceMonitor::Geometry& geometry, double radius_m) {
  constexpr double kStep_s = 0.01;
  ClearanceMonitor monitor(geometry, radius_m);
  const int samples = static_cast<int>(std::ceil(reference.duration_s() / kStep_s)) + 1;
  Eigen::Vector3d last_W = reference.sample(0.0).p_W;
  double free_m = -1.0;  // arc length still inside the last clearance
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector3d p_W = reference.sample(std::min(k * kStep_s, reference.duration_s())).p_W;
    free_m -= (p_W - last_W).norm();
    last_W = p_W;
    if (free_m > 0.0) continue;
    const ClearanceMonitor::Sample c = monitor.query(p_W, k * kStep_s);
    if (!c.clearance_m) return "";  // nothing to meet
    if (*c.clearance_m < 0.0) {
      const ObjectClearance& entry = monitor.clearances()[static_cast<std::size_t>(c.nearest)];
      std::ostringstream m;
      m << "its path meets '" << entry.name << "' at (" << p_W.x() << ", " << p_W.y() << ", "
        << p_W.z() << "), " << k * kStep_s << " s into the reference";
      return m.str();
    }
    free_m = *c.clearance_m;
  }
  return "";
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
  const bool sampling = planning::isSamplingPlanner(s.planner.type);
  const double inflation_m = s.planner.safety_radius_m + s.vehicle.collision_radius_m;
  const auto t_grid = Clock::now();
  // The planner sees the known objects only (the others it can learn of by sensing them).
  std::optional<World> known_world;
  if (s.world.hasUnknownObjects()) known_world = knownPart(s.world);
  const World& prior = known_world ? *known_world : s.world;
  // The sampling planners check the world's exact geometry, not the grid.
  std::unique_ptr<const ClearanceMonitor::Geometry> geometry;
  if (sampling) geometry = std::make_unique<const ClearanceMonitor::Geometry>(prior);
  // The grid is built once, for the planner; one that ignores obstacles needs none. A sampling
  // planner's path is smoothed against the grid's distance field like a grid planner's.
  // Jump point search and the sampling planners read the grid where they go (the search its
  // blocked cells, the smoother the distance field along the path): it is computed there, by
  // chunk. A* and the planners that read every cell get the whole grid at once.
  std::optional<WorldGrid> grid;
  std::optional<LazyWorldGrid> lazy;
  const bool jump_point = s.planner.type == planning::PlannerType::kAstar &&
                          s.planner.search == planning::GridSearch::kJumpPoint &&
                          s.planner.astar.connectivity == planning::Connectivity::k26;
  if (sampling || jump_point) {
    lazy.emplace(buildLazyWorldGrid(prior, s.planner.resolution_m, inflation_m));
  } else if (planning::makePlanner(s.planner.type)->needsGrid()) {
    grid.emplace(buildWorldGrid(prior, s.planner.resolution_m, inflation_m));
  }
  PlanningMap map;
  if (grid) {
    map.blocked = &grid->blocked;
    map.distance = &grid->distance;
  } else if (lazy) {
    map.bricks = &lazy->blocked;
    map.distance = &lazy->distance;
  }
  map.geometry = geometry.get();
  map.prepare_ms = millisecondsSince(t_grid);
  PlanStart start;
  start.p_W = s.mission.start_W;
  start.yaw_rad = 0.0;  // the flight starts at identity attitude
  MissionPlan plan = planOnMap(s, map, start);
  // Every planner checks a model of the world (a grid, sampled motions): what is flown is
  // checked against the exact geometry once more (the grid's, from the same objects).
  if (plan.found() && s.planner.type != PlannerType::kStraight) {
    if (!geometry) geometry = std::make_unique<const ClearanceMonitor::Geometry>(prior);
    plan.collision_detail =
        referenceContact(plan.trajectory(), *geometry, s.vehicle.collision_radius_m);
    if (!plan.collision_detail.empty()) {
      plan.status = planning::PlannerStatus::kNoPath;
      plan.reference = std::monostate{};
    }
  }
  return plan;
}

MissionPlan planOnMap(const Scenario& s, const PlanningMap& map, const PlanStart& start) {
  const bool sampling = planning::isSamplingPlanner(s.planner.type);
  const double inflation_m = s.planner.safety_radius_m + s.vehicle.collision_radius_m;
  if (sampling && map.geometry == nullptr) {
    throw std::logic_error("planOnMap: a sampling planner needs the map's exact geometry");
  }
  // Jump point search on the grid computed where it goes; on a dense map (re-planning's online
  // map) A*, the same cost: JPS would first copy the map into its bricks at every re-plan, and
  // measured slower there (replan_forest: 17.3 ms a re-plan against A*'s 11.2).
  const planning::GridSearch search =
      map.bricks != nullptr ? s.planner.search : planning::GridSearch::kAStar;
  const std::unique_ptr<planning::Planner> planner =
      sampling ? makeSamplingPlanner(s.planner.type, s.planner.ompl, *map.geometry, s.world.bounds,
                                     inflation_m)
               : planning::makePlanner(s.planner.type, s.planner.astar, s.planner.apf_aco, search);
  MissionPlan plan;
  plan.planner = planner->name();
  const Eigen::Vector3d start_W = start.p_W;
  const Eigen::Vector3d goal_W = start.goal_W.value_or(missionGoal(s));
  const std::uint64_t seed = streamSeed(s.sim.seed, start.stream);
  const bool has_grid = map.blocked != nullptr || map.bricks != nullptr;
  const bool gridded = has_grid && (planner->needsGrid() || sampling);
  if (gridded)
    plan.grid = map.blocked != nullptr ? map.blocked->geometry() : map.bricks->geometry();
  if ((planner->needsGrid() || sampling) && !gridded) {
    throw std::logic_error("planOnMap: the planner needs the map's grid");
  }
  const Eigen::Vector3d search_from_W = start.search_from_W.value_or(start_W);
  const planning::PlanningProblem problem =
      !gridded ? planning::PlanningProblem::withoutGrid(start_W, goal_W, seed)
      : map.blocked != nullptr
          ? planning::PlanningProblem(*map.blocked, search_from_W, goal_W, seed)
          : planning::PlanningProblem(*map.bricks, search_from_W, goal_W, seed);
  planning::PlannerResult r = planner->solve(problem);
  plan.status = r.status;
  if (gridded) plan.grid_ms = map.prepare_ms + r.setup_ms;
  plan.time_ms = r.time_ms;
  plan.nodes_expanded = r.nodes_expanded;
  plan.iterations = sampling ? r.iterations : r.best_iteration;
  plan.planner_seed = r.seed;
  plan.best_cost_per_iteration = std::move(r.best_cost_per_iteration);
  plan.cost_progress = std::move(r.cost_progress);
  plan.first_solution_ms = r.first_solution_ms;
  if (!plan.found()) return plan;
  if (sampling) {
    // The same line-of-sight shortcut as the grid planners', against the exact geometry.
    plan.grid_path_W = r.path_W;
    const ExactMotionChecker checker(*map.geometry, inflation_m, s.world.bounds,
                                     s.planner.ompl.motion_resolution_m);
    plan.path_W = shortcutPath(checker, r.path_W);
    // A search from an escape point (re-planning from inside the inflation): the path still
    // starts where the vehicle is.
    if (start.search_from_W) plan.path_W.insert(plan.path_W.begin(), start_W);
  } else if (gridded) {
    plan.grid_path_W = std::move(r.path_W);
    const std::vector<Eigen::Vector3i> shortcut = map.blocked != nullptr
                                                      ? planning::shortcutPath(*map.blocked, r.path)
                                                      : planning::shortcutPath(*map.bricks, r.path);
    // Fly from the exact start to the exact goal through the shortcut's interior corners.
    plan.path_W = planning::cellCenters_W(*plan.grid, shortcut);
    plan.path_W.front() = start_W;
    plan.path_W.back() = goal_W;
    if (plan.path_W.size() == 1) plan.path_W.push_back(goal_W);
  } else {
    plan.path_W = std::move(r.path_W);
  }
  if (start.inspection_pass) appendInspectionPass(s, plan);
  buildReference(s, gridded ? map.distance : nullptr, start.yaw_rad, start.may_blend_initial_yaw,
                 plan);
  return plan;
}

}  // namespace uavsim::sim
