#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planning/switched_trajectory.h"
#include "planning/trajectory.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/mission/route_leg.h"

namespace uavsim::sim {

// Stage "route": the legs of a waypoints or patrol mission as they are flown, and the return
// home of any mission at mission.return_home_pct (docs/planning.md, "Waypoints and patrols").
//
// Leg k is flown from the departure of leg k - 1 (0 for the first) until its own departure on
// the reference (the last leg until the flight ends): over that time the stage keeps the
// vehicle's closest approach to its target, when it first came within the leg's tolerance and
// how long it stayed within it (dwell_done_s).
//
// Return home: at the first control step at which the battery's charge is at or below
// return_home_pct, the reference is braked along its own curve (BrakingTrajectory, from the
// current speed at trajectory.max_accel / 1.5) and, from where that stops, the scenario's planner
// plans on the known world (the world model's grid, as the mission planner) back to
// mission.start, where the vehicle hovers. The legs not yet flown are abandoned. Without a path
// the vehicle stays braked, hovering where it stopped (the summary says no path was found).
//
// Reads FlightData's t_s, x, ref and battery_remaining_pct; writes nothing of it: the control step
// samples track().
class RouteStage {
 public:
  // `track`: the reference upstream (it must outlive the stage); `legs`: the plan's.
  RouteStage(const FlightModel& model, const planning::Trajectory& track,
             const std::vector<RouteLeg>& legs);

  const planning::Trajectory& track() const { return switched_; }
  // At each control step, before the reference is sampled; true at the step it turns home.
  bool update(const FlightData& d);
  // After each physics step, with the state at t_s.
  void record(double t_s, const Eigen::Vector3d& p_W);

  bool returningHome() const { return summary_.returned_home; }
  std::optional<RouteSummary> summary() const;

 private:
  void turnHome(const FlightData& d, double charge_pct);

  const FlightModel& model_;
  const planning::Trajectory& track_;
  planning::SwitchedTrajectory switched_;
  std::vector<RouteLeg> legs_;
  std::optional<double> return_pct_;
  std::size_t active_ = 0;
  RouteSummary summary_;
};

// The first leg flown and not reached (a waypoint missed; the leg a return home interrupted is
// abandoned, not missed), or null.
const LegResult* missedLeg(const RouteSummary& route);

}  // namespace uavsim::sim
