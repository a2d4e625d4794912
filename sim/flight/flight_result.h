#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/clearance/clearance_events.h"
#include "sim/flight/inspection_summary.h"
#include "sim/mission/route_leg.h"
#include "sim/model/mission.h"
#include "sim/model/world.h"

namespace uavsim::sim {

// kLanding: a land mission touched down off its pad or faster than max_touchdown_speed.
enum class Failure {
  kNone,
  kCollision,
  kTimeout,
  kDiverged,
  kClearance,
  kNoPath,
  kLanding,
  kBattery,      // the battery's voltage under load fell to its cut-off
  kOutOfBounds,  // the vehicle left the world's bounds (by more than kOutOfBoundsMargin_m)
  kBlocked,      // re-planning found no path for replanning.blocked_timeout_s
};

// Every reason a flight can fail with, in the order above (runs.csv's reader takes these, a
// batch's summary.json counts each).
inline constexpr Failure kFailureReasons[] = {
    Failure::kCollision, Failure::kTimeout,     Failure::kDiverged,
    Failure::kClearance, Failure::kNoPath,      Failure::kLanding,
    Failure::kBattery,   Failure::kOutOfBounds, Failure::kBlocked};

// How far beyond the world's bounds the vehicle's centre may go before the flight fails.
inline constexpr double kOutOfBoundsMargin_m = 1.0;

// The contract's spelling ("collision", ...); null for kNone is the caller's business.
const char* failureName(Failure failure);

// One row of trajectory.csv.
struct LogRow {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_ref_W = Eigen::Vector3d::Zero();
  double yaw_ref_rad = 0.0;
  Eigen::Vector4d thrust_N = Eigen::Vector4d::Zero();
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();
  std::optional<double> clearance_m;  // none when the world has nothing to be near
  // Beyond the contract's columns (appended to trajectory.csv after them):
  Eigen::Vector4d q_WB = Eigen::Vector4d(1, 0, 0, 0);  // attitude, w, x, y, z
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();   // body rates, rad/s
  Eigen::Vector4d rotor_speed_radps = Eigen::Vector4d::Zero();
  Eigen::Vector3d p_est_W = Eigen::Vector3d::Zero();  // the position the controller was given
  std::optional<double> battery_v;                    // under the last load; none: no battery
  std::optional<double> battery_remaining_pct;        // state of charge, of the rated capacity
};

// A moving obstacle's poses at the log rows' times: its centre and its heading (about z).
struct ObstaclePath {
  std::vector<Eigen::Vector3d> p_W;
  std::vector<double> yaw_rad;
};

// The landing block of summary.json (land missions). The touchdown fields are none when the
// vehicle never touched down.
struct LandingSummary {
  std::string pad;
  std::optional<double> touchdown_time_s;
  std::optional<double> touchdown_speed_mps;  // |v| over the last step before the contact
  std::optional<double> position_error_m;     // horizontal, vehicle centre to pad centre
  std::optional<Eigen::Vector2d> offset_m;    // the same as x, y: vehicle minus pad centre
  bool on_pad = false;                        // the first contact was the pad's, within it
};

// The battery block of summary.json (a vehicle with a battery).
struct BatterySummary {
  double consumed_mah = 0.0;
  double end_voltage_v = 0.0;  // under the last load
  double min_voltage_v = 0.0;
  double remaining_pct = 100.0;  // state of charge, of the rated capacity
};

// The sortie block of summary.json (an inspect_line stretch): which sortie of how many, from
// where, over what, and the plan's estimate of it (docs/osm.md, "Sorties").
struct SortieSummary {
  int sortie = 1;  // 1-based
  int of = 1;
  Eigen::Vector3d takeoff_W = Eigen::Vector3d::Zero();
  std::string from_tower, to_tower;  // the first span's first tower and the last span's last
  int spans = 0;
  // A piece of a span too long for one sortie: from and to how far along its pass, m.
  std::optional<SortieEnds> piece;
  double length_m = 0.0;
  double time_s = 0.0;
  double energy_wh = 0.0;
  std::optional<double> reserve_pct, charge_left_pct;  // none without a battery
  bool over_time_limit = false;  // its estimate outlasts the time limit (Sortie::over_time_limit)
};
// A waypoints or patrol mission's legs as flown (summary.json `route`).
struct LegResult {
  std::size_t index = 0;                // 0-based, in flight order
  std::optional<std::size_t> waypoint;  // into mission.waypoints; none: home
  int lap = 1;
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();
  double tolerance_m = 0.5;
  double dwell_s = 0.0;      // asked for
  bool started = false;      // its time on the reference came (not abandoned by a return home)
  bool interrupted = false;  // a return home broke it off
  bool reached = false;      // came within tolerance_m
  std::optional<double> reached_t_s;
  std::optional<double> closest_m;  // none: not started
  double dwell_done_s = 0.0;        // time within tolerance_m while the leg was flown
};
struct RouteSummary {
  std::vector<LegResult> legs;
  int legs_done = 0;  // reached, in order, before any return home
  bool returned_home = false;
  std::optional<double> return_t_s, return_charge_pct;
  std::optional<double> home_closest_m;  // after the return
};

// The flown sortie of `mission`; none for a mission that is no stretch.
std::optional<SortieSummary> sortieSummary(const Mission& mission);

// One row of detail.csv (sim.detail_log): everything an exact replay of a physics step needs,
// taken just before the step from t_s to t_s + dt.
struct DetailRow {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_WB = Eigen::Vector4d::Zero();  // w, x, y, z
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  Eigen::Vector4d rotor_speed_radps = Eigen::Vector4d::Zero();  // held over the step
  Eigen::Vector4d rotor_accel_radps2 = Eigen::Vector4d::Zero();
  Eigen::Vector4d thrust_factor = Eigen::Vector4d::Ones();  // ground effect
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();
};

// One re-plan (the replanning block of summary.json).
struct Replan {
  double t_s = 0.0;         // the check that found the conflict
  double handover_s = 0.0;  // when the braking takes over (t_s + the allowance)
  double brake_s = 0.0;     // how long it brakes; the new plan's reference starts after it
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();  // where the new plan starts
  double plan_time_ms = 0.0;  // measured: planning on the map, smoothing, the reference
  bool late = false;          // plan_time_ms exceeded the allowance
  std::string reason;         // what the reference came near ("map" changes) or "retry"
  bool found = false;         // false: no path, the vehicle brakes and hovers
  // Stopped at the allowance (wall clock), without a path: the reference flown stays as it was.
  bool stopped = false;
  // The reference abandoned at the hand-over, from there to its end (sampled).
  std::vector<Eigen::Vector3d> abandoned_W;
};

// The replanning block of summary.json (replanning.enabled).
struct ReplanningSummary {
  std::vector<Replan> replans;  // every attempt, found or not
  int count = 0;                // re-plans that found a path
  int stopped = 0;              // re-plans stopped at planning_allowance_s (Replan::stopped)
  double plan_time_ms_mean = 0.0;
  double plan_time_ms_max = 0.0;
  double flown_m = 0.0;           // the true path's length
  double extra_distance_m = 0.0;  // flown_m less the original plan's length
  int map_revisions = 0;          // map updates seen that added occupied cells
  // Time the reference spent stalled away from the goal: slower than kStallFraction of
  // trajectory.max_speed, its speed changing slower than kStallFraction of max_accel, and not
  // turning in place (a crawl, or a hold), in stretches of at least kMinStall_s (so that the
  // instants in which a re-plan's braking ends and its new reference starts do not add up).
  double stalled_s = 0.0;
  static constexpr double kStallFraction = 0.05;
  static constexpr double kMinStall_s = 1.0;
};

// When the range sensor first returned a beam from an unknown object (summary.json `mapping`).
struct DetectionSummary {
  std::string object;
  std::optional<double> time_s;   // none: never seen
  std::optional<double> range_m;  // the beam's measured range then
};

// The online map's quality at the end of the flight (docs/sensing.md, "metrics"), against the
// true world voxelised on the planning grid. Cells are the grid's; the ground is not counted.
struct MappingSummary {
  std::int64_t scans = 0;
  std::int64_t rays = 0;
  std::vector<DetectionSummary> unknown_objects;  // in world order
  // True occupied cells with a free face (what a sensor can see) within max range of a sensor
  // position of the flight, and the fraction of them the map holds; the same for the cells of
  // unknown objects alone (not in the prior).
  std::int64_t surface_cells_in_reach = 0;
  std::optional<double> held_fraction;
  std::int64_t unknown_surface_cells_in_reach = 0;
  std::optional<double> unknown_held_fraction;
  // Occupied cells of the map, those the true world does not occupy (count, share of the map's
  // occupied cells), and those of them farther than one cell from any truly occupied cell.
  std::int64_t occupied_cells = 0;
  std::int64_t false_occupied_cells = 0;
  std::optional<double> false_occupied_fraction;
  std::int64_t false_occupied_beyond_one_cell = 0;
  std::uint64_t revision = 0;      // the map's MapView::revision() at the end
  double scan_time_us_mean = 0.0;  // cast and insertion of one scan (machine-dependent)
};

// The MPC's QP (controller.preset mpc): Clp's solve time per control step and the steps whose
// solve was not optimal and fell back (control/mpc_controller.h).
struct QpSummary {
  double solve_us_mean = 0.0;
  double solve_us_max = 0.0;
  std::size_t fallbacks = 0;
};

struct PlanningSummary {
  std::string planner;
  double time_ms = 0.0;
  std::optional<std::int64_t> nodes_expanded;
  double path_length_m = 0.0;
  std::optional<int> iterations;
  std::vector<Eigen::Vector3d> path_W;  // the path the reference follows
  std::vector<RouteLeg> legs;           // waypoints and patrol
};

// Everything one flight produced: the numbers of summary.json and the logged rows.
struct FlightResult {
  std::string scenario;
  std::optional<GeoReference> geo;  // the world's `geo` (an imported world), for its attribution
  std::uint64_t seed = 0;
  bool success = false;
  Failure failure = Failure::kNone;
  std::string failure_detail;  // a sentence for people (e.g. what diverged)

  PlanningSummary planning;

  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  double energy_wh = 0.0;
  double max_jerk_mps3 = 0.0;
  double mean_jerk_mps3 = 0.0;

  double tracking_mean_m = 0.0;
  double tracking_rmse_m = 0.0;
  double tracking_max_m = 0.0;
  double yaw_rmse_rad = 0.0;
  std::optional<double> final_horizontal_rmse_m;
  std::optional<double> final_vertical_rmse_m;
  // RMSE of the estimate's position against the truth, at the control steps (ekf only).
  std::optional<double> estimate_rmse_m;

  std::vector<ObjectClearance> clearance_per_object;  // every object, line and the ground
  std::vector<CollisionEvent> collisions;
  std::optional<LandingSummary> landing;  // land missions only

  double control_step_us_mean = 0.0;
  double control_step_us_max = 0.0;
  std::optional<QpSummary> qp;  // controller.preset mpc only

  std::optional<BatterySummary> battery;  // none: vehicle.battery none
  std::optional<MappingSummary> mapping;  // none: no range sensor
  std::string map_bt;  // the final online map as an OctoMap .bt file (sim.save_map only)
  std::optional<ReplanningSummary> replanning;  // none: replanning off
  std::optional<SortieSummary> sortie;          // none: no inspect_line stretch
  std::optional<RouteSummary> route;            // none: no waypoints or patrol mission

  std::vector<LogRow> log;
  std::vector<DetailRow> detail;  // sim.detail_log only
  // Where each moving obstacle (disturbances.dynamic_obstacles, in order) was at each log row's
  // time, as flown: what the report draws.
  std::vector<ObstaclePath> obstacle_paths;
  std::optional<InspectionSummary> inspection;  // none: no camera
  std::vector<CoverageRow> coverage;            // coverage.csv: every target sample

  // The smallest clearance over all objects; none when there is no object.
  const ObjectClearance* minClearance() const;
};

}  // namespace uavsim::sim
