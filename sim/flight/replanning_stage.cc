#include "sim/flight/replanning_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <variant>

#include "planning/braking_trajectory.h"
#include "planning/distance_field.h"
#include "planning/planner_factory.h"
#include "sim/base/random_streams.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/mission/mission_planner.h"
#include "sim/mission/world_grid.h"
#include "sim/sampling/exact_motion.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

bool blockedIn(const planning::OccupancyGrid& g, const Eigen::Vector3i& c) {
  return g.contains(c) && g.occupied(c);
}

// The reference from t0_s to its end, every 0.25 s (for the report's abandoned references).
std::vector<Eigen::Vector3d> sampleFrom(const planning::Trajectory& t, double t0_s) {
  std::vector<Eigen::Vector3d> out;
  const double end_s = std::max(t0_s, t.duration_s());
  for (double s = t0_s; s < end_s; s += 0.25) out.push_back(t.sample(s).p_W);
  out.push_back(t.sample(end_s).p_W);
  return out;
}

// The world the sampling planners check on a re-plan: the world's objects and lines with every
// cell the map has sensed since the start as a box.
World sensedWorld(const World& world, const planning::OccupancyGrid& now,
                  const planning::OccupancyGrid& prior) {
  World w = knownPart(world);
  const planning::GridGeometry& g = now.geometry();
  for (std::int64_t i = 0; i < now.cellCount(); ++i) {
    if (!now.occupiedAt(i) || prior.occupiedAt(i)) continue;
    WorldObject o;
    o.name = "sensed_" + std::to_string(i);
    o.object_class = ObjectClass::kGeneric;
    o.shape = BoxShape{Eigen::Vector3d::Constant(g.resolution_m())};
    o.X_WO = Eigen::Isometry3d(Eigen::Translation3d(g.cellCenter_W(g.cellFromFlat(i))));
    w.objects.push_back(std::move(o));
  }
  return w;
}

// nearestFree() for the sampling planners, which check the exact geometry (a cell free on the
// grid can still be within the inflation of a sensed cell's box): when `checker` refuses p_W,
// the nearest cell centre it takes.
std::optional<Eigen::Vector3d> nearestValid(const ExactMotionChecker& checker,
                                            const planning::GridGeometry& g,
                                            const Eigen::Vector3d& p_W) {
  if (checker.isValid(p_W)) return std::nullopt;
  return nearestEscape(
      g, p_W, [&](const Eigen::Vector3i& n) { return checker.isValid(g.cellCenter_W(n)); });
}

}  // namespace

bool mayFlyOffHeading(const Scenario& s, bool backs_out) {
  const auto& range = s.disturbances.sensors.range;
  return backs_out || !range || range->horizontal_fov_deg >= 360.0;
}

namespace {

// The plan's reference, owned.
std::unique_ptr<const planning::Trajectory> takeReference(MissionPlan& plan) {
  if (auto* b = std::get_if<planning::BsplineTrajectory>(&plan.reference)) {
    return std::make_unique<planning::BsplineTrajectory>(std::move(*b));
  }
  if (auto* p = std::get_if<planning::PolylineTrajectory>(&plan.reference)) {
    return std::make_unique<planning::PolylineTrajectory>(std::move(*p));
  }
  return nullptr;
}

}  // namespace

ReplanningStage::ReplanningStage(const FlightModel& model, const planning::Trajectory& reference,
                                 double original_length_m)
    : ReplanningStage(model.scenario, reference, original_length_m, model.world.get()) {}

ReplanningStage::ReplanningStage(const Scenario& s, const planning::Trajectory& reference,
                                 double original_length_m, const WorldModel* world)
    : s_(s),
      enabled_(s.replanning.enabled),
      reference_(reference),
      switched_(reference),
      original_length_m_(original_length_m),
      check_clock_(s.replanning.rate_hz),
      check_step_s_(0.5 * s.planner.resolution_m / s.trajectory.max_speed_mps) {
  if (!enabled_) return;
  // What the first plan knew: the world's known objects (planMission's prior).
  if (!world) {
    own_world_ = std::make_unique<const WorldModel>(s.world);
    world = own_world_.get();
  }
  prior_ = &world->knownOccupancy(s.planner.resolution_m);
  inflated_ = std::make_unique<planning::InflatedMap>(
      *prior_, planningInflation_m(s) + 0.5 * s.planner.resolution_m,
      groundBand(prior_->geometry(), s.world.ground_height_m, planningInflation_m(s)));
  known_ = std::make_unique<planning::OccupancyGrid>(inflated_->blocked());
}

ReplanningStage::~ReplanningStage() = default;

void ReplanningStage::watch(const planning::MapView& map) { map_ = &map; }

const planning::Trajectory& ReplanningStage::track() const {
  return enabled_ ? static_cast<const planning::Trajectory&>(switched_) : reference_;
}

std::optional<ReplanningStage::Conflict> ReplanningStage::check(double t_s) const {
  const planning::OccupancyGrid& blocked = inflated_->blocked();
  const planning::GridGeometry& g = blocked.geometry();
  const double end_s = std::min(t_s + s_.replanning.horizon_s, switched_.duration_s());
  for (double t = t_s;; t += check_step_s_) {
    const double tc = std::min(t, end_s);
    const Eigen::Vector3d p = switched_.sample(tc).p_W;
    const Eigen::Vector3i c = g.cellOf(p);
    if (blockedIn(blocked, c) && !blockedIn(*known_, c)) return Conflict{tc, p};
    if (tc >= end_s) break;
  }
  return std::nullopt;
}

void ReplanningStage::update(const FlightData& d) {
  if (!enabled_ || blocked_) return;
  if (last_p_W_) {
    summary_.flown_m += (d.x.p_W - *last_p_W_).norm();
    // The reference since the last control step: stalled when it crawls or holds short of the
    // goal. Braking to rest, starting from rest and turning in place are manoeuvres: their
    // speed or yaw changes (at the limits) through the slow band, a stall's does not.
    const double speed = d.ref.v_W.norm();
    const double along_mps2 =
        speed > 0.0 ? std::abs(d.ref.a_W.dot(d.ref.v_W)) / speed : d.ref.a_W.norm();
    const double slow = ReplanningSummary::kStallFraction;
    const bool stalled = speed < slow * s_.trajectory.max_speed_mps &&
                         along_mps2 < slow * s_.trajectory.max_accel_mps2 &&
                         !(speed == 0.0 && d.ref.yaw_rate_radps != 0.0) &&
                         (d.ref.p_W - s_.mission.goal_W).norm() > s_.success.goal_tolerance_m;
    if (stalled) {
      stall_stretch_s_ += d.t_s - last_update_s_;
    } else {
      if (stall_stretch_s_ >= ReplanningSummary::kMinStall_s) {
        summary_.stalled_s += stall_stretch_s_;
      }
      stall_stretch_s_ = 0.0;
    }
  }
  last_p_W_ = d.x.p_W;
  last_update_s_ = d.t_s;
  if (s_.mission.type == MissionType::kInspectLine &&
      (d.x.p_W - missionGoal(s_)).norm() <= s_.success.goal_tolerance_m) {
    pass_started_ = true;
  }
  if (!check_clock_.dueAt(d.t_s)) return;
  ++checks_;
  if (pass_started_ && !s_.mission.stretch.empty()) advancePass(d.x.p_W);
  // Without a map (no range sensor) nothing is ever sensed: the prior stays all there is.
  if (map_ != nullptr && (checks_ == 1 || map_->revision() != revision_)) {
    revision_ = map_->revision();
    if (!inflated_->update(map_->occupancy()).empty()) ++summary_.map_revisions;
  }
  if (holding_) {
    if (d.t_s - holding_since_s_ >= s_.replanning.blocked_timeout_s) {
      blocked_ = true;
      return;
    }
    replan(d, "retry", std::nullopt);
    return;
  }
  if (const auto conflict = check(d.t_s)) replan(d, "sensed", conflict);
}

// The pass point the vehicle has got to: the nearest of the next kPassWindow points within
// kOnPass_m of it (none on a way round between two pieces).
void ReplanningStage::advancePass(const Eigen::Vector3d& p_W) {
  constexpr std::size_t kPassWindow = 64;
  constexpr double kOnPass_m = 2.0;
  const std::vector<Eigen::Vector3d>& track = s_.mission.track_W;
  double best_m = kOnPass_m;
  for (std::size_t k = pass_reached_; k < std::min(track.size(), pass_reached_ + kPassWindow);
       ++k) {
    const double d_m = (track[k] - p_W).norm();
    if (d_m <= best_m) best_m = d_m, pass_reached_ = k;
  }
}

std::optional<std::size_t> ReplanningStage::resumePoint(const std::optional<Conflict>& conflict) {
  const std::vector<Eigen::Vector3d>& track = s_.mission.track_W;
  std::size_t from = pass_reached_ + 1;
  if (conflict) {
    // The pass point nearest the conflict, looking no further ahead than the horizon reaches.
    const std::size_t window =
        static_cast<std::size_t>(std::ceil(s_.replanning.horizon_s * s_.trajectory.max_speed_mps)) +
        16;
    double best_m = 1e300;
    for (std::size_t k = pass_reached_; k < std::min(track.size(), pass_reached_ + window); ++k) {
      const double d_m = (track[k] - conflict->p_W).norm();
      if (d_m < best_m) best_m = d_m, from = k + 1;
    }
  } else if (resume_) {
    from = *resume_;
  }
  const planning::OccupancyGrid& blocked = inflated_->blocked();
  resume_.reset();
  for (std::size_t k = from; k < track.size(); ++k) {
    if (!blockedIn(blocked, blocked.geometry().cellOf(track[k]))) {
      resume_ = k;
      break;
    }
  }
  return resume_;
}

void ReplanningStage::replan(const FlightData& d, const char* reason,
                             const std::optional<Conflict>& conflict) {
  const auto t0 = Clock::now();
  const double handover_s = d.t_s + s_.replanning.planning_allowance_s;
  const auto [piece, local_s] = switched_.pieceAt(handover_s);
  const planning::SpeedLimits limits{s_.trajectory.max_speed_mps, s_.trajectory.max_accel_mps2,
                                     s_.trajectory.max_jerk_mps3};
  const double brake_s = planning::BrakingTrajectory::brakeDuration_s(*piece, local_s, limits);
  auto brake = std::make_unique<planning::BrakingTrajectory>(*piece, local_s, brake_s);

  // Plan on the current map from where the braking stops.
  const planning::OccupancyGrid& occupancy = inflated_->occupancy();
  const bool sampling = isSamplingPlanner(s_.planner.type);
  std::optional<planning::DistanceField> distance;
  std::unique_ptr<const ClearanceMonitor::Geometry> geometry;
  if (s_.trajectory.smoothing == Smoothing::kBspline) distance.emplace(occupancy);
  if (sampling) {
    geometry = std::make_unique<const ClearanceMonitor::Geometry>(
        sensedWorld(s_.world, occupancy, *prior_));
  }
  PlanningMap map;
  map.blocked = &inflated_->blocked();
  map.distance = distance ? &*distance : nullptr;
  map.geometry = geometry.get();
  PlanStart start;
  start.p_W = brake->stop_W();
  if (sampling) {
    const ExactMotionChecker checker(*geometry, planningInflation_m(s_), s_.world.bounds,
                                     s_.planner.ompl.motion_resolution_m);
    start.search_from_W = nearestValid(checker, occupancy.geometry(), start.p_W);
  } else {
    start.search_from_W = nearestFree(inflated_->blocked(), start.p_W);
  }
  start.yaw_rad = brake->sample(brake_s).yaw_rad;
  start.stream = streams::kReplanner;
  start.may_blend_initial_yaw = mayFlyOffHeading(s_, start.search_from_W.has_value());
  start.inspection_pass = !pass_started_;
  if (pass_started_ && !s_.mission.stretch.empty()) {
    // A stretch goes on past what was sensed: from the first point of the pass beyond it that
    // the map leaves free (none: straight back to where it took off).
    const std::optional<std::size_t> resume = resumePoint(conflict);
    start.inspection_pass = resume.has_value();
    start.pass_from = resume.value_or(0);
    if (!resume) start.goal_W = s_.mission.goal_W;
  } else if (pass_started_) {
    start.goal_W = s_.mission.track_W.back();
  }
  // The loop hands a new plan over planning_allowance_s after the check: with stop_late, a search
  // still running past that (wall clock) could not have been flown then, and stops.
  if (s_.replanning.stop_late) {
    start.stop = planning::PlannerTermination::at(
        t0 + std::chrono::duration_cast<Clock::duration>(
                 std::chrono::duration<double>(s_.replanning.planning_allowance_s)));
  }
  MissionPlan plan = planOnMap(s_, map, start);
  const bool stopped = plan.status == planning::PlannerStatus::kStopped;
  bool found = plan.found();
  // A planner that ignores obstacles (straight) must not be sent into what was sensed.
  if (found && !sampling && !plannerInfo(s_.planner.type).needs_grid) {
    const planning::Trajectory& t = plan.trajectory();
    for (double s = 0.0; s <= t.duration_s() && found; s += check_step_s_) {
      const Eigen::Vector3i c = occupancy.geometry().cellOf(t.sample(s).p_W);
      found = !(blockedIn(inflated_->blocked(), c) && !blockedIn(*known_, c));
    }
  }
  Replan r;
  r.t_s = d.t_s;
  r.handover_s = handover_s;
  r.brake_s = brake_s;
  r.start_W = start.p_W;
  r.found = found;
  r.stopped = stopped;
  std::ostringstream why;
  if (conflict) {
    why << "the reference at t = " << conflict->t_s << " s enters space sensed since the plan";
  } else {
    why << reason;
  }
  r.reason = why.str();
  // A stopped re-plan keeps the reference as it was: the next check tries again.
  const bool first_failure = !found && !stopped && !holding_;
  if (found || first_failure) {
    r.abandoned_W = sampleFrom(switched_, handover_s);
    const planning::Trajectory& braking = switched_.switchAt(handover_s, std::move(brake));
    (void)braking;
  }
  if (found) {
    switched_.switchAt(handover_s + brake_s, takeReference(plan));
    known_ = std::make_unique<planning::OccupancyGrid>(inflated_->blocked());
    holding_ = false;
    ++summary_.count;
  } else if (first_failure) {
    holding_ = true;
    holding_since_s_ = d.t_s;
  } else if (stopped) {
    ++summary_.stopped;
  }
  r.plan_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  r.late = r.plan_time_ms > 1e3 * s_.replanning.planning_allowance_s;
  summary_.replans.push_back(std::move(r));
}

std::optional<ReplanningSummary> ReplanningStage::summary() const {
  if (!enabled_) return std::nullopt;
  ReplanningSummary out = summary_;
  double sum = 0.0;
  for (const Replan& r : out.replans) {
    sum += r.plan_time_ms;
    out.plan_time_ms_max = std::max(out.plan_time_ms_max, r.plan_time_ms);
  }
  out.plan_time_ms_mean = out.replans.empty() ? 0.0 : sum / out.replans.size();
  out.extra_distance_m = out.flown_m - original_length_m_;
  if (stall_stretch_s_ >= ReplanningSummary::kMinStall_s) out.stalled_s += stall_stretch_s_;
  return out;
}

}  // namespace uavsim::sim
