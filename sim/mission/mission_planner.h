#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "planning/brick_grid.h"
#include "planning/bspline_trajectory.h"
#include "planning/distance_field.h"
#include "planning/grid_geometry.h"
#include "planning/leg_sequence_trajectory.h"
#include "planning/occupancy_grid.h"
#include "planning/path_smoother.h"
#include "planning/planner.h"
#include "planning/planner_status.h"
#include "planning/trajectory.h"
#include "sim/base/random_streams.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/mission/route_leg.h"
#include "sim/mission/world_model.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// What planning a scenario's mission produced (plan.json and the planning block of
// summary.json), and the reference the flight tracks.
struct MissionPlan {
  std::string planner;  // the contract's name: "astar", "apf_aco", "aco", "apf", "straight",
                        // "rrt_star", "informed_rrt_star", "bit_star", "prm_star", "rrt_connect"
  planning::PlannerStatus status = planning::PlannerStatus::kNoPath;
  std::optional<planning::GridGeometry> grid;  // none for the straight planner
  std::vector<Eigen::Vector3d> grid_path_W;    // the raw path: cell centres, or a sampling
                                               // planner's states
  std::vector<Eigen::Vector3d> path_W;         // the shortcut path, from the exact start to the
                                               // exact goal (straight segments)
  std::vector<Eigen::Vector3d> smoothed_W;     // the B-spline sampled; empty without smoothing
  double time_ms = 0.0;  // the search (A* query, the colony's iterations, the descent)
  double grid_ms = 0.0;  // everything before it: voxelising, distance field, inflation, and the
                         // planner's own set-up (A*'s move masks, the potential field's
                         // distance transform)
  std::optional<std::int64_t> nodes_expanded;  // A*: expansions; ant colony: cells entered by
                                               // all ants; apf: cells of the descent
  std::optional<int> iterations;  // ant colony: the 1-based iteration that found the final best;
                                  // sampling planners: the iterations run
  std::optional<std::uint64_t> planner_seed;  // ant colony: its stream seed
  // Ant colony: the best cost L + omega / C (metres) after each iteration.
  std::vector<double> best_cost_per_iteration;
  // Sampling planners: each improvement of the best cost (time into the search, iteration,
  // cost), and when the first path was found.
  std::vector<planning::PlannerResult::CostImprovement> cost_progress;
  std::optional<double> first_solution_ms;
  double path_length_m = 0.0;  // of what is flown: the curve when smoothing, else path_W
  std::optional<planning::SmoothedPath> smoothing;  // bspline smoothing on a grid planner
  // The reference for found plans: a BsplineTrajectory (smoothing: bspline) or the straight
  // segments of path_W, each flown rest to rest (smoothing: none).
  // Waypoints and patrol: the legs, each planned and smoothed on its own, flown in turn.
  std::variant<std::monostate, planning::PolylineTrajectory, planning::BsplineTrajectory,
               planning::LegSequenceTrajectory>
      reference;
  std::vector<RouteLeg> legs;  // waypoints and patrol

  // A path the planner found but the flight would not survive: where its reference meets the
  // exact geometry (planMission's check), in words; the status is then kNoPath.
  std::string collision_detail;

  bool found() const { return status == planning::PlannerStatus::kFound; }
  // The reference; throws std::logic_error when the plan found no path.
  const planning::Trajectory& trajectory() const;
};

// Plans the mission of `scenario` with its planner and builds the reference. A planner that
// finds no path returns a plan with that status (not an exception). The ant colony draws from
// streamSeed(scenario.sim.seed, "planner"). The vehicle starts at yaw 0: a B-spline reference
// first turns in place to the path's heading. Every planner's reference but the straight
// one's (the segment, flown as asked) is checked against the exact geometry of what the
// planner knows: one that meets it is no path, never flown (collision_detail says where).
MissionPlan planMission(const Scenario& scenario);
// The same on the world's model (its grids and geometry built once, kept for the next plan and
// the flight): `world` must be the model of scenario.world.
MissionPlan planMission(const Scenario& scenario, const WorldModel& world);

// What a plan is made on: the grid a grid planner searches (occupancy inflated by the safety
// radius and the vehicle's) with the distance field the smoother keeps clear of, and for the
// sampling planners the exact geometry. Re-planning passes the online map's.
struct PlanningMap {
  // The grid: dense, or computed where the search goes (the jump point search's); one of them for
  // a grid planner.
  const planning::OccupancyGrid* blocked = nullptr;
  const planning::BrickGrid* bricks = nullptr;
  const planning::DistanceField* distance = nullptr;
  const ClearanceMonitor::Geometry* geometry = nullptr;
  double prepare_ms = 0.0;  // what building them took (MissionPlan::grid_ms)
};

// Where a plan starts: at rest at p_W, facing yaw_rad (a B-spline reference first turns in
// place to the path's heading; a polyline keeps the yaw).
struct PlanStart {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  std::string_view stream = streams::kPlanner;  // the randomised planners' (streamSeed)
  // inspect_line: plan to the pass's point pass_from and fly the pass on from it (the planner
  // flying round what lies between its pieces), then, for a sortie, back to its take-off point.
  bool inspection_pass = true;
  std::size_t pass_from = 0;
  std::optional<Eigen::Vector3d> goal_W;  // instead of missionGoal(scenario)
  // The grid search starts from the cell of this point instead of p_W's (re-planning from a
  // point inside the inflation: the nearest free cell); the path still starts at p_W.
  std::optional<Eigen::Vector3d> search_from_W;
  // A B-spline reference may, where that is faster, fly its first stretch turning from yaw_rad
  // to the next heading instead of first turning in place (re-planning: a path that backs out
  // flies it without turning round; planning::fastestSmoothing).
  bool may_blend_initial_yaw = false;
  // Ends each leg's search (status kStopped; re-planning past its allowance). Never, by default.
  planning::PlannerTermination stop;
  // The reference's top speed instead of trajectory.max_speed (a waypoint's speed_mps).
  std::optional<double> max_speed_mps;
};

// The world model's map of what the planner knows, as planMission plans on it: `lazy` holds the
// grid a jump point search or sampling planner reads where it goes (it must outlive the map).
PlanningMap knownPlanningMap(const Scenario& scenario, const WorldModel& world,
                             std::optional<LazyWorldGrid>& lazy);

// The planning of planMission() on a given map from a given start to missionGoal(scenario)
// (or start.goal_W).
// Throws std::logic_error when the planner needs what `map` lacks.
MissionPlan planOnMap(const Scenario& scenario, const PlanningMap& map, const PlanStart& start);

// The point the planner plans to: the goal of a goto mission, the approach point of a landing.
Eigen::Vector3d missionGoal(const Scenario& scenario);

// The centre of the nearest cell within kEscapeCells of p_W's cell that `free` takes, in the
// order of their distance to p_W (a cell behind `toward`, from p_W, counting as farther than any
// ahead of it), the first of equals in the loop's order; none when no cell is.
inline constexpr int kEscapeCells = 3;
std::optional<Eigen::Vector3d> nearestEscape(
    const planning::GridGeometry& grid, const Eigen::Vector3d& p_W,
    const std::function<bool(const Eigen::Vector3i&)>& free,
    const Eigen::Vector3d& toward = Eigen::Vector3d::Zero());

// The centre of the nearest free cell (nearestEscape), when p_W's cell is blocked (a stop inside
// the inflation of something sensed late, a point of an inspection pass nearer the line than a
// cell's width); none otherwise.
std::optional<Eigen::Vector3d> nearestFree(const planning::OccupancyGrid& blocked,
                                           const Eigen::Vector3d& p_W,
                                           const Eigen::Vector3d& toward = Eigen::Vector3d::Zero());
std::optional<Eigen::Vector3d> nearestFree(const planning::BrickGrid& blocked,
                                           const Eigen::Vector3d& p_W,
                                           const Eigen::Vector3d& toward = Eigen::Vector3d::Zero());

}  // namespace uavsim::sim
