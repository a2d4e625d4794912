#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/model/sorties.h"

namespace uavsim::sim {

// What a scenario's mission asks (SCENARIO_FORMAT.md, `mission`), validated by the loader
// (sim/scenario/scenario.h), with its geometry resolved against the world after loading
// (sim/mission/mission_geometry.h).

enum class MissionType { kGoto, kInspectLine, kLand, kWaypoints, kPatrol, kInspectTower };

// One point of a waypoints or patrol mission (mission.waypoints).
struct Waypoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::optional<double> yaw_rad;    // faced while dwelling; none: the leg's arrival heading
  std::optional<double> speed_mps;  // the top speed of the leg to it; none: trajectory.max_speed
  double dwell_s = 0.0;             // held there, at rest, before the next leg
  double tolerance_m = 0.5;         // reached within it (default success.goal_tolerance)
};
// The charge an until_reserve patrol turns home at when return_home_pct is not given.
inline constexpr double kDefaultReservePct = 30.0;

// mission.initial: the state the flight starts in at mission.start (physics and estimator).
struct InitialState {
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw (ZYX)
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  // body rates
};

struct Mission {
  MissionType type = MissionType::kGoto;
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_W = Eigen::Vector3d::Zero();  // goto
  std::string line;                                  // inspect_line: a power line of the world
  double standoff_m = 5.0;                           // inspect_line, inspect_tower
  // inspect_tower: a tower of the world (an object of class tower), flown round at the standoff
  // (sim/mission/tower_pattern.h); the pattern's speed, computed with its pass, caps the flight's.
  std::string tower;
  std::optional<double> pattern_speed_mps;
  double height_offset_m = 2.0;  // inspect_line
  // inspect_line of a stretch (instead of `line`): the spans of a circuit, between two towers
  // when named (docs/osm.md, "Inspecting a line"), flown as sorties from the take-off points
  // (mission.start when none are given), each within the battery's endurance less reserve_pct.
  std::string circuit, from_tower, to_tower;
  std::vector<Eigen::Vector3d> takeoff_points_W;
  double reserve_pct = 20.0;
  // The sortie flown, 1-based (mission.sortie, default 1); all_sorties (`sortie: all`): a batch
  // run i flies sortie i mod N + 1.
  int sortie = 1;
  bool all_sorties = false;
  // Computed at load: the stretch in flight order and its sorties. The flight takes off from the
  // flown sortie's take-off point (start_W), flies its spans' passes (track_W, made by
  // resolveMissionGeometry) and ends back there (goal_W).
  std::vector<StretchSpan> stretch;
  SortiePlan sorties;
  bool returns = false;             // the flight plans back to start_W after the pass
  std::string pad;                  // land: a landing pad of the world
  double approach_height_m = 3.0;   // land: of the approach point above the pad's top
  double descent_speed_mps = 0.25;  // land: the final descent's vertical speed
  // land, computed by resolveMissionGeometry(): the point above the pad's centre the planner plans
  // to, approach_height above the pad or, when something overhangs it, the highest point below the
  // overhang from which the column down to the pad is clear.
  Eigen::Vector3d approach_W = Eigen::Vector3d::Zero();
  // inspect_line, computed by resolveMissionGeometry(): the inspection pass, standoff beside the
  // line's outermost conductor on the start's side and height_offset above it, about every metre
  // along the line from the end nearer the start; trimmed at both ends to where it is clear of
  // every object by safety_radius. goal_W is its last point (a sortie: its take-off point).
  std::vector<Eigen::Vector3d> track_W;
  // A stretch's pass in the pieces clear of everything by safety_radius: [begin, end) of
  // track_W each; the planner flies around what lies between two (one piece for a single line).
  std::vector<std::pair<std::size_t, std::size_t>> track_pieces;
  // waypoints and patrol: the points flown in order from start_W (goal_W is the last one a
  // waypoints mission reaches; a patrol's is start_W, where it ends).
  std::vector<Waypoint> waypoints;
  // patrol: the laps of the waypoints (repeat), or until_reserve: laps until the battery falls to
  // return_home_pct; then back to start_W.
  int repeat = 1;
  bool until_reserve = false;
  // Any mission with a battery: at this charge (%) the rest is abandoned and the vehicle flies
  // back to start_W and hovers there. None: never.
  std::optional<double> return_home_pct;
  InitialState initial;
};

}  // namespace uavsim::sim
