#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>

#include "planning/inflated_map.h"
#include "planning/map_view.h"
#include "planning/switched_trajectory.h"
#include "planning/trajectory.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/flight/rate_clock.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Re-planning in flight (the scenario's replanning block; docs/replanning.md). At rate_hz, on
// a control step, the remaining reference over the next horizon_s is sampled (every half cell
// at the top speed) against the map's occupancy inflated as the mission planner inflates it
// (safety radius plus vehicle radius, plus half a cell, and the band above the ground). A
// sample in a cell blocked now that was not blocked on the map the current plan was made on
// is a conflict: the current reference is braked along its own curve from the hand-over
// (the check's time plus planning_allowance_s; BrakingTrajectory, so position, velocity and
// acceleration are continuous), and the scenario's planner plans on the current map from where
// that braking stops to the mission's goal; the new reference takes over there at rest. Without
// a path the vehicle stays braked, hovering, the planner is tried again at every check, and
// after blocked_timeout_s the flight fails "blocked".
//
// The planning time is measured (wall clock) and reported per re-plan; the loop grants it the
// fixed allowance, so a run stays a pure function of its scenario. A plan that took longer than
// the allowance is marked late.
//
// Reads FlightData's t_s, x (the true position, for the distance flown) and ref (the reference
// of the last control step, for the time it stalled); writes nothing of it: the control step
// samples track().
// Whether a re-plan's reference may fly its first stretch off its heading, turning on the way
// instead of first in place (PlanStart::may_blend_initial_yaw): where the range sensor sees all
// round (or there is none), or where the path first backs out of an inflation into the space
// just flown. A sensor that looks ahead (a depth camera) otherwise faces where the vehicle goes.
bool mayFlyOffHeading(const Scenario& s, bool backs_out);

class ReplanningStage {
 public:
  // `reference`: the planned reference, which must outlive the stage; `original_length_m` its
  // length (the plan's). Reads the world model's voxelisation of the known world (the prior).
  ReplanningStage(const FlightModel& model, const planning::Trajectory& reference,
                  double original_length_m);
  // The same with the scenario's world model, or one of its own when `world` is null.
  ReplanningStage(const Scenario& scenario, const planning::Trajectory& reference,
                  double original_length_m, const WorldModel* world = nullptr);
  ~ReplanningStage();
  ReplanningStage(const ReplanningStage&) = delete;
  ReplanningStage& operator=(const ReplanningStage&) = delete;

  bool enabled() const { return enabled_; }
  // The map re-planning watches (the flight's online map, or a test's); it must outlive the
  // stage and cover the mission's planning grid. Without one nothing is ever sensed.
  void watch(const planning::MapView& map);

  // What the vehicle tracks: the reference as re-planned so far.
  const planning::Trajectory& track() const;

  // At each control step, before the reference is sampled.
  void update(const FlightData& d);
  // Whether the flight must end with failure "blocked" (no path for blocked_timeout_s).
  bool blocked() const { return blocked_; }
  std::optional<ReplanningSummary> summary() const;

 private:
  struct Conflict {
    double t_s;
    Eigen::Vector3d p_W;
  };
  std::optional<Conflict> check(double t_s) const;
  void replan(const FlightData& d, const char* reason, const std::optional<Conflict>& conflict);
  // A stretch (docs/osm.md): how far along its pass the vehicle is, and where a re-plan joins it.
  void advancePass(const Eigen::Vector3d& p_W);
  std::optional<std::size_t> resumePoint(const std::optional<Conflict>& conflict);

  const Scenario& s_;
  const bool enabled_;
  const planning::Trajectory& reference_;
  planning::SwitchedTrajectory switched_;
  double original_length_m_;
  const planning::MapView* map_ = nullptr;
  std::unique_ptr<planning::InflatedMap> inflated_;
  std::unique_ptr<planning::OccupancyGrid> known_;  // blocked when the current plan was made
  std::unique_ptr<const WorldModel> own_world_;     // when not given one
  const planning::OccupancyGrid* prior_ = nullptr;  // the world's known objects
  std::uint64_t revision_ = 0;
  RateClock check_clock_;  // rate_hz, on control steps
  std::int64_t checks_ = 0;
  double check_step_s_;
  bool holding_ = false;  // braked without a path
  double holding_since_s_ = 0.0;
  bool blocked_ = false;
  bool pass_started_ = false;          // inspect_line: the vehicle reached the pass
  std::size_t pass_reached_ = 0;       // a stretch: the track point it has got to
  std::optional<std::size_t> resume_;  // and where the last re-plan joined it again
  std::optional<Eigen::Vector3d> last_p_W_;
  double last_update_s_ = 0.0;
  double stall_stretch_s_ = 0.0;  // the current stretch of a stalled reference
  ReplanningSummary summary_;
};

}  // namespace uavsim::sim
