#include "sim/flight/route_stage.h"

#include <algorithm>
#include <memory>
#include <utility>

#include "planning/braking_trajectory.h"
#include "sim/mission/mission_planner.h"

namespace uavsim::sim {

RouteStage::RouteStage(const FlightModel& model, const planning::Trajectory& track,
                       const std::vector<RouteLeg>& legs)
    : model_(model),
      track_(track),
      switched_(track),
      legs_(legs),
      return_pct_(model.scenario.mission.return_home_pct) {
  summary_.legs.resize(legs_.size());
  for (std::size_t k = 0; k < legs_.size(); ++k) {
    LegResult& r = summary_.legs[k];
    r.index = k;
    r.waypoint = legs_[k].waypoint;
    r.lap = legs_[k].lap;
    r.target_W = legs_[k].target_W;
    r.tolerance_m = legs_[k].tolerance_m;
    r.dwell_s = legs_[k].dwell_s;
  }
}

bool RouteStage::update(const FlightData& d) {
  if (!return_pct_ || summary_.returned_home) return false;
  const std::optional<double> charge_pct = d.battery_remaining_pct;
  if (!charge_pct || *charge_pct > *return_pct_) return false;
  turnHome(d, *charge_pct);
  return true;
}

void RouteStage::turnHome(const FlightData& d, double charge_pct) {
  const Scenario& s = model_.scenario;
  summary_.returned_home = true;
  summary_.return_t_s = d.t_s;
  summary_.return_charge_pct = charge_pct;
  // Brake along the reference: from its speed now at 2/3 of the acceleration limit
  // (BrakingTrajectory decelerates at most 1.5 v / brake_s).
  const double speed_mps = track_.sample(d.t_s).v_W.norm();
  const double brake_s = std::max(0.2, 1.5 * speed_mps / s.trajectory.max_accel_mps2);
  const planning::Trajectory& braking = switched_.switchAt(
      d.t_s, std::make_unique<planning::BrakingTrajectory>(track_, d.t_s, brake_s));
  const planning::TrajectorySample stop = braking.sample(brake_s);
  std::optional<LazyWorldGrid> lazy;
  const PlanningMap map = knownPlanningMap(s, *model_.world, lazy);
  PlanStart start;
  start.p_W = stop.p_W;
  start.yaw_rad = stop.yaw_rad;
  start.goal_W = s.mission.start_W;
  start.stream = "return_home";
  // The stop may lie within a cell of something the legs pass close to: search from the
  // nearest free cell, the path still starts where the vehicle stops.
  if (map.blocked) start.search_from_W = nearestFree(*map.blocked, stop.p_W);
  if (map.bricks) start.search_from_W = nearestFree(*map.bricks, stop.p_W);
  MissionPlan plan = planOnMap(s, map, start);
  if (!plan.found()) return;  // braked: hovering where it stopped
  std::unique_ptr<const planning::Trajectory> home;
  if (auto* b = std::get_if<planning::BsplineTrajectory>(&plan.reference)) {
    home = std::make_unique<planning::BsplineTrajectory>(std::move(*b));
  } else if (auto* p = std::get_if<planning::PolylineTrajectory>(&plan.reference)) {
    home = std::make_unique<planning::PolylineTrajectory>(std::move(*p));
  }
  if (home) switched_.switchAt(d.t_s + brake_s, std::move(home));
}

void RouteStage::record(double t_s, const Eigen::Vector3d& p_W) {
  if (summary_.returned_home) {
    const double d_m = (p_W - model_.scenario.mission.start_W).norm();
    summary_.home_closest_m = std::min(summary_.home_closest_m.value_or(d_m), d_m);
  }
  if (legs_.empty()) return;
  // The leg flown now: a return home ends the one it interrupted.
  if (summary_.returned_home && t_s > *summary_.return_t_s) return;
  while (active_ + 1 < legs_.size() && t_s >= legs_[active_].departure_s) ++active_;
  LegResult& r = summary_.legs[active_];
  r.started = true;
  const double d_m = (p_W - r.target_W).norm();
  r.closest_m = std::min(r.closest_m.value_or(d_m), d_m);
  if (d_m <= r.tolerance_m) {
    if (!r.reached) r.reached_t_s = t_s;
    r.reached = true;
    r.dwell_done_s += model_.dt_s;
  }
}

std::optional<RouteSummary> RouteStage::summary() const {
  if (legs_.empty() && !return_pct_) return std::nullopt;
  RouteSummary out = summary_;
  if (out.returned_home && active_ < out.legs.size()) out.legs[active_].interrupted = true;
  out.legs_done = 0;
  for (const LegResult& r : out.legs) {
    if (!r.reached) break;
    ++out.legs_done;
  }
  return out;
}

const LegResult* missedLeg(const RouteSummary& route) {
  for (const LegResult& r : route.legs) {
    if (!r.started) break;
    if (!r.reached && !r.interrupted) return &r;
  }
  return nullptr;
}

}  // namespace uavsim::sim
