#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "control/cascade_gains.h"
#include "control/controller_presets.h"
#include "control/indi_options.h"
#include "control/mpc_options.h"
#include "control/reactive_options.h"
#include "planning/ant_colony_options.h"
#include "planning/astar_options.h"
#include "planning/planner_options.h"
#include "sim/model/dynamic_obstacle.h"
#include "sim/model/mission.h"
#include "sim/physics/vehicle_params.h"
#include "sim/physics/wind_options.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/key_location.h"
#include "sim/scenario/override.h"
#include "sim/scenario/planner_types.h"
#include "sim/scenario/world.h"
#include "sim/sensors/camera_options.h"
#include "sim/sensors/gps_options.h"
#include "sim/sensors/imu_options.h"
#include "sim/sensors/obstacle_sensor_options.h"
#include "sim/sensors/range_sensor_options.h"

namespace uavsim::sim {

struct MissionKeys;  // sim/scenario/mission_keys.h

// Plain, validated description of one flight: what SCENARIO_FORMAT.md's scenario file
// says, with units in the names and every default filled in. Built by loadScenario().

// The planner's own types, so that each parameter lives in one struct: the YAML keys of
// planner.astar and planner.apf_aco fill planning's options directly.
using PlannerType = planning::PlannerType;

// What the sampling planners minimise (planner.ompl.objective).
enum class SamplingObjective {
  kLength,           // path length
  kLengthClearance,  // the integral of 1 + clearance_weight / (1 + clearance) along the path
};

// planner.ompl: the options of the OMPL planners (rrt_star, informed_rrt_star, bit_star,
// prm_star, rrt_connect); docs/planning.md.
struct SamplingOptions {
  // The search ends after `iterations` iterations (0: no such budget) or after time_limit_s,
  // whichever comes first. The iteration budget makes a plan a function of the seed; a time limit
  // that ends the search first makes it depend on the machine's speed.
  double time_limit_s = 10.0;
  std::int64_t iterations = 3000;
  double range_m = 0.0;     // the longest tree edge of RRT*, Informed RRT*, RRT-Connect; 0: OMPL's
  double goal_bias = 0.05;  // RRT* and Informed RRT*: the share of samples drawn at the goal
  SamplingObjective objective = SamplingObjective::kLength;
  double clearance_weight = 1.0;  // of length_clearance, metres
  // Motion checks advance by the exact clearance; where it is below this, by this step.
  double motion_resolution_m = 0.05;
};

struct PlannerParams {
  PlannerType type = PlannerType::kAstar;
  double resolution_m = 1.0;
  double safety_radius_m = 1.0;
  planning::AStarOptions astar;
  // planner.search: how the grid planner searches (jps by default; the same costs).
  planning::GridSearch search = planning::GridSearch::kJumpPoint;
  // Also read by the apf and aco baselines (see planning::makePlanner). Defaults from Table 1 of
  // the landing study.
  planning::AntColonyOptions apf_aco;
  SamplingOptions ompl;
};

enum class Smoothing { kBspline, kNone };

struct TrajectoryParams {
  Smoothing smoothing = Smoothing::kBspline;
  double max_speed_mps = 3.0;
  double max_accel_mps2 = 2.0;
  double max_jerk_mps3 = 5.0;
};

// controller.preset: control's table of presets (control/controller_presets.h).
using ControllerPreset = control::ControllerPreset;
enum class Estimator { kTruth, kEkf };

struct ControllerParams {
  ControllerPreset preset = ControllerPreset::kCascade;
  Estimator estimator = Estimator::kTruth;
  bool reactive = true;
  // The reactive layer (controller.avoidance): a sensed dynamic obstacle predicted to come
  // within safety_radius_m (surface to surface) inside horizon_s pushes the reference away.
  // The flight sets vehicle_radius_m (the vehicle's collision radius) and static_clearance.
  control::ReactiveParams avoidance;
  control::CascadeGains gains;  // the preset's, with the scenario's overrides applied
  control::MpcParams mpc;       // kMpc (controller.mpc)
  control::IndiParams indi;     // kIndi (controller.indi)
};

// disturbances.sensors.preset: kGps, the GPS and IMU as given; kVisual, a camera-based
// position pipeline in place of the GPS (docs/sensing.md "Visual feedback").
enum class SensingPreset { kGps, kVisual };

struct SensorParams {
  SensingPreset preset = SensingPreset::kGps;
  GpsParams gps;
  ImuParams imu;
  ObstacleSensorParams obstacles;
  std::optional<RangeSensorParams> range;  // none: no range sensor, no online map
};

struct Disturbances {
  WindParams wind;
  SensorParams sensors;
  std::vector<DynamicObstacle> dynamic_obstacles;
};

struct SimParams {
  int physics_hz = 1000;
  int control_hz = 500;
  int log_hz = 100;
  int clearance_hz = 100;
  bool detail_log = false;  // detail.csv: the state and rotor speeds at every physics step
  int detail_log_hz = 0;    // detail.csv's rows per second (RateClock); 0: every physics step
  bool save_map = false;    // map.bt: the online map at the end (needs a range sensor)
  double max_time_s = 120.0;
  std::uint64_t seed = 1;
};

struct SuccessCriteria {
  double goal_tolerance_m = 0.5;
  double min_clearance_m = 0.5;
  double max_touchdown_speed_mps = 0.5;
  double settle_time_s = 1.0;  // the vehicle must stay within goal_tolerance this long
};

// A Monte Carlo variation of one scalar of the scenario, by its dotted path.
struct Variation {
  enum class Kind { kUniform, kNormal, kChoice };
  std::string path;
  Kind kind = Kind::kUniform;
  double a = 0.0;                                     // uniform: lo; normal: mean
  double b = 0.0;                                     // uniform: hi; normal: sigma
  std::optional<std::pair<double, double>> truncate;  // normal only
  std::vector<std::string> choices;                   // choice
  KeyLocation where;                                  // of its entry in monte_carlo.variations
};

// Obstacles placed at random in every run of a batch (monte_carlo.obstacles): `count`
// copies of one shape, positions uniform in `region`, yaw uniform in `yaw_deg`, centres
// at least `min_spacing_m` apart, and every obstacle at least `keep_clear_m` (and at
// least safety_radius + vehicle radius) from the mission's start and goal, measured
// from the obstacle's surface (its bounding box for a mesh). They join the run's world
// as objects named random_1, random_2, ...
struct RandomObstacles {
  int count = 0;
  ObjectClass object_class = ObjectClass::kGeneric;
  Shape shape;  // box, sphere, cylinder or mesh
  Bounds region;
  std::pair<double, double> yaw_deg{0.0, 0.0};
  double min_spacing_m = 0.0;
  double keep_clear_m = 0.0;
  bool known = true;  // see WorldObject::known
  KeyLocation where;  // of monte_carlo.obstacles
};

struct MonteCarloParams {
  int runs = 100;
  std::uint64_t seed = 1;
  std::vector<Variation> variations;
  std::optional<RandomObstacles> obstacles;
};

// Re-planning in flight (the scenario's replanning block, docs/replanning.md): at rate_hz the
// remaining reference over the next horizon_s is checked against the online map; where it comes
// within the planner's inflation of occupied space the current plan did not know, the planner
// plans again from the state at the hand-over, planning_allowance_s after the check.
struct ReplanningParams {
  bool enabled = false;
  double rate_hz = 5.0;
  double horizon_s = 4.0;
  double planning_allowance_s = 0.2;  // the planning time the loop grants a re-plan
  // A search still running at the allowance (wall clock) is stopped: off by default, so that a
  // run stays a pure function of (scenario, seed) on any machine and under any load.
  bool stop_late = false;
  double blocked_timeout_s = 5.0;     // hovering without a path this long fails "blocked"
};

struct Scenario {
  std::string name;
  std::string file;
  World world;
  VehicleParams vehicle;
  Mission mission;
  PlannerParams planner;
  TrajectoryParams trajectory;
  ControllerParams controller;
  Disturbances disturbances;
  SimParams sim;
  SuccessCriteria success;
  MonteCarloParams monte_carlo;
  ReplanningParams replanning;
  std::optional<CameraParams> camera;  // vehicle.payload.camera; none: no camera, no inspection
  InspectionCriteria inspection;
};

// How far the planners keep the vehicle's centre from geometry: planner.safety_radius plus the
// vehicle's collision radius (every grid's inflation, every exact check's margin).
inline double planningInflation_m(const Scenario& s) {
  return s.planner.safety_radius_m + s.vehicle.collision_radius_m;
}

// Loads and validates a scenario file and its world, with `overrides` (--set) applied
// first. Throws LoadError (located message) for anything the contract does not accept.
// The mission's geometry against the world (start and goal clear of obstacles, the landing
// approach, the inspection pass) is left to resolveMissionGeometry()
// (sim/mission/mission_geometry.h); loadMission() there does both. `options`: what the load may
// take (--allow-large); the document's runs keep them.
Scenario loadScenario(const std::string& path, const std::vector<Override>& overrides = {},
                      const LoadOptions& options = {});

// A scenario file read once, with its --set values applied: the runs of a batch are built
// from it with their sampled values (validated like values in the file) without reading any
// file again, and share its loaded world (meshes, voxels, catenaries). Throws LoadError as
// loadScenario() does.
class ScenarioDocument {
 public:
  ScenarioDocument(const std::string& path, const std::vector<Override>& overrides = {},
                   const LoadOptions& options = {});
  // The text `document` read (its world too, when the overrides keep it), with `overrides`
  // instead of its own: no file is read again (the Python Scenario's set()).
  ScenarioDocument(const ScenarioDocument& document, const std::vector<Override>& overrides);
  ~ScenarioDocument();
  ScenarioDocument(const ScenarioDocument&) = delete;
  ScenarioDocument& operator=(const ScenarioDocument&) = delete;

  // The scenario as the file and its --set values say.
  const Scenario& base() const;
  // Where base()'s mission keys were written (for resolveMissionGeometry()).
  const MissionKeys& missionKeys() const;
  // The scenario with `extra` applied after the --set values, as if they were more of them;
  // safe to call from several threads at once. `keys`, when given, receives where its mission's
  // keys were written.
  Scenario instantiate(const std::vector<Override>& extra, MissionKeys* keys = nullptr) const;
  // The text of the scalar at `key` (a --set path) with the --set values applied; none when
  // the document has no scalar there (a key left to its default, a map, a sequence).
  std::optional<std::string> scalar(const std::string& key) const;
  // YAML to paste below `scenario:` that sets each of `values` (--set paths): the maps down
  // to each key, and a key inside a sequence as the whole sequence, its other elements as
  // the document (with its --set values) has them. Flow-style sequences, one map per level.
  std::string fragment(const std::vector<Override>& values) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether `path` holds a world (a top-level `world:` and no `scenario:`) or a scenario.
// Throws LoadError for a file that cannot be read or parsed.
bool isWorldFile(const std::string& path, const LoadOptions& options = {});

// Loads and validates a world file. Throws LoadError.
World loadWorld(const std::string& path, const LoadOptions& options = {});

}  // namespace uavsim::sim
