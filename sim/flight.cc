#include "sim/flight.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "sim/actuation_stage.h"
#include "sim/clearance_stage.h"
#include "sim/control_stage.h"
#include "sim/estimation_stage.h"
#include "sim/flight_data.h"
#include "sim/flight_log.h"
#include "sim/flight_metrics.h"
#include "sim/landing_phase.h"
#include "sim/mission_planner.h"
#include "sim/moving_obstacles.h"
#include "sim/physics/euler_angles.h"
#include "sim/physics/physics_world.h"
#include "sim/physics/wind_field.h"
#include "sim/reactive_stage.h"
#include "sim/sensors/random_streams.h"
#include "sim/world_physics.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Beyond these the state is not a flight any more but a numerical blow-up.
constexpr double kDivergedSpeed_mps = 100.0;
constexpr double kDivergedRate_radps = 200.0;
constexpr double kDivergedDistance_m = 1.0e4;

std::string divergence(const RigidState& x) {
  if (!x.p_W.allFinite() || !x.v_W.allFinite() || !x.omega_B.allFinite() ||
      !x.q_WB.coeffs().allFinite()) {
    return "the state is no longer finite";
  }
  if (x.v_W.norm() > kDivergedSpeed_mps) return "speed above 100 m/s";
  if (x.omega_B.norm() > kDivergedRate_radps) return "body rate above 200 rad/s";
  if (x.p_W.norm() > kDivergedDistance_m) return "more than 10 km from the origin";
  return "";
}

// Where the vehicle is outside the world's bounds by more than the margin, or "".
std::string outOfBounds(const Bounds& bounds, const Eigen::Vector3d& p_W) {
  const bool inside = ((p_W.array() >= bounds.min_W.array() - kOutOfBoundsMargin_m) &&
                       (p_W.array() <= bounds.max_W.array() + kOutOfBoundsMargin_m))
                          .all();
  if (inside) return "";
  std::ostringstream m;
  m << "left the world bounds at [" << p_W.transpose() << "]";
  return m.str();
}

// A goto or inspect_line mission is done once the reference has ended and the vehicle has
// stayed within goal_tolerance of the goal for settle_time.
class GoalSettle {
 public:
  GoalSettle(const Scenario& s, double reference_duration_s, double dt_s)
      : goal_W_(s.mission.goal_W),
        tolerance_m_(s.success.goal_tolerance_m),
        settle_time_s_(s.success.settle_time_s),
        reference_duration_s_(reference_duration_s),
        dt_s_(dt_s) {}

  void update(double t_s, const Eigen::Vector3d& p_W) {
    const bool at_goal = t_s >= reference_duration_s_ && (p_W - goal_W_).norm() <= tolerance_m_;
    settled_s_ = at_goal ? settled_s_ + dt_s_ : 0.0;
    settled_ = at_goal && settled_s_ + 1e-12 >= settle_time_s_;
  }
  bool settled() const { return settled_; }

 private:
  Eigen::Vector3d goal_W_;
  double tolerance_m_;
  double settle_time_s_;
  double reference_duration_s_;
  double dt_s_;
  double settled_s_ = 0.0;
  bool settled_ = false;
};

// The verdict of a flight that neither collided nor diverged.
void judge(const Scenario& s, bool settled, FlightResult& r) {
  const ObjectClearance* closest = r.minClearance();
  if (closest && closest->min_m < s.success.min_clearance_m) {
    r.failure = Failure::kClearance;
    r.failure_detail = "came within " + std::to_string(closest->min_m) + " m of " + closest->name;
  } else if (r.landing) {
    const LandingSummary& l = *r.landing;
    if (!l.touchdown_time_s) {
      r.failure = Failure::kTimeout;
      r.failure_detail = "did not touch down within sim.max_time";
    } else if (!l.on_pad) {
      r.failure = Failure::kLanding;
      r.failure_detail = "touched down off pad '" + l.pad + "'";
    } else if (*l.touchdown_speed_mps > s.success.max_touchdown_speed_mps) {
      r.failure = Failure::kLanding;
      r.failure_detail = "touched down at " + std::to_string(*l.touchdown_speed_mps) +
                         " m/s, above success.max_touchdown_speed";
    }
  } else if (!settled) {
    r.failure = Failure::kTimeout;
    r.failure_detail = "did not settle at the goal within sim.max_time";
  }
}

}  // namespace

FlightResult fly(const Scenario& s, const SharedFlightData& shared) {
  const MissionPlan plan = planMission(s);
  PlanningSummary summary;
  summary.planner = plan.planner;
  summary.time_ms = plan.time_ms;
  summary.nodes_expanded = plan.nodes_expanded;
  summary.iterations = plan.iterations;
  summary.path_length_m = plan.path_length_m;
  summary.path_W = plan.path_W;
  if (!plan.found()) {
    FlightResult r;
    r.scenario = s.name;
    r.seed = s.sim.seed;
    r.planning = std::move(summary);
    r.failure = Failure::kNoPath;
    r.failure_detail = "the planner found no path (" + std::string(toString(plan.status)) + ")";
    return r;
  }
  const planning::Trajectory& reference = plan.trajectory();
  return flyReference(s, reference, std::move(summary), shared);
}

FlightResult flyReference(const Scenario& s, const planning::Trajectory& reference,
                          PlanningSummary plan, const SharedFlightData& shared) {
  FlightResult r;
  r.scenario = s.name;
  r.seed = s.sim.seed;
  r.planning = std::move(plan);

  // The model: the vehicle starts at rest at the start, rotors at hover speed.
  const double dt_s = 1.0 / s.sim.physics_hz;
  FlightData d;
  d.x.p_W = s.mission.start_W;
  d.x.v_W.setZero();
  d.x.q_WB.setIdentity();
  d.x.omega_B.setZero();
  PhysicsWorld physics(s.vehicle, s.world.ground_height_m, d.x, dt_s);
  ActuationStage actuation(s, dt_s);
  ControlStage control(s);
  WindField wind(s.disturbances.wind, s.world.ground_height_m, dt_s,
                 streamSeed(s.sim.seed, "wind"));
  addWorldToPhysics(s.world, physics);
  MovingObstacles moving(s, physics);
  std::unique_ptr<ClearanceMonitor::Geometry> own_geometry;
  if (!shared.clearance) own_geometry = std::make_unique<ClearanceMonitor::Geometry>(s.world);
  const ClearanceMonitor::Geometry& geometry = shared.clearance ? *shared.clearance : *own_geometry;
  ClearanceStage clearance(s, geometry);
  EstimationStage estimation(s, d.x);
  ReactiveStage reactive(s, geometry, !moving.empty());
  LandingPhase landing(s, reference);  // a landing appends the final descent to the reference
  const planning::Trajectory& track = landing.track();
  GoalSettle settle(s, reference.duration_s(), dt_s);
  FlightLog log(s.sim.physics_hz, s.sim.log_hz);
  FlightMetrics metrics(1.0 / s.sim.log_hz, landing.landing());
  d.thrust_cmd_N = actuation.motors().thrust_N();
  d.ref = track.sample(0.0);

  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(s.sim.max_time_s / dt_s));
  const auto loop_start = Clock::now();
  d.x = physics.state();
  for (d.n = 0; d.n <= max_steps; ++d.n) {
    d.t_s = static_cast<double>(d.n) * dt_s;
    if (!moving.empty()) moving.moveTo(d.t_s, physics);
    estimation.update(d);
    reactive.sense(d, moving.truths());
    // Wind, clearance and log sample the state at t, before this step moves it.
    d.wind_W = wind.advance(d.t_s, d.x.p_W);
    clearance.sample(d, moving);
    if (log.sample(d, actuation.motors().thrust_N(), r.log) && !landing.touchedDown()) {
      metrics.addLoggedVelocity(d.x.v_W);  // the touchdown's impact is not a manoeuvre
    }
    if (settle.settled() || d.n == max_steps || landing.finished(d.t_s)) break;
    landing.advance(d.t_s, clearance, s);

    if (landing.touchedDown()) {
      d.thrust_cmd_N.setZero();  // motors off
    } else if (control.due(d.n)) {
      d.ref = track.sample(d.t_s);
      const control::ReferencePoint target =
          reactive.adjust({d.ref.p_W, d.ref.v_W, d.ref.a_W, d.ref.yaw_rad, d.ref.yaw_rate_radps}, d,
                          control.dt_s());
      estimation.recordError(d);
      if (!control.update(d, target)) {
        r.failure = Failure::kDiverged;
        r.failure_detail = "the controller was given a non-finite state or reference";
        break;
      }
      metrics.addControlStep(d.t_s, d.x.p_W - d.ref.p_W,
                             wrapAngle(rollPitchYaw(d.x.q_WB).z() - d.ref.yaw_rad));
    }

    actuation.update(d, physics);
    const Eigen::Vector3d v_before_W = d.x.v_W;
    physics.step(actuation.motors().speed_radps(), d.wind_W);
    metrics.addEnergy(actuation.motors().mechanicalPower_W() + s.vehicle.avionics_power_W, dt_s);
    d.x = physics.state();
    const double t_next_s = d.t_s + dt_s;
    d.a_W = (d.x.v_W - v_before_W) / dt_s;
    // First: nothing below may be asked of a state that is no longer a flight.
    if (const std::string why = divergence(d.x); !why.empty()) {
      r.failure = Failure::kDiverged;
      r.failure_detail = why;
      ++d.n;
      break;
    }
    if (const std::string why = outOfBounds(s.world.bounds, d.x.p_W); !why.empty()) {
      r.failure = Failure::kOutOfBounds, r.failure_detail = why, ++d.n;
      break;
    }

    if (landing.touchedDown()) {
      // Resting on the pad, motors off: only a blow-up still counts.
    } else if (!physics.contacts().empty() &&
               landing.touchdown(physics, d.x, v_before_W, t_next_s)) {
      if (const auto final_rmse = metrics.finalRmse_m()) {
        r.final_horizontal_rmse_m = final_rmse->first;
        r.final_vertical_rmse_m = final_rmse->second;
      }
    } else if (!physics.contacts().empty()) {
      r.collisions = clearance.collisions(d.x.p_W, t_next_s, physics, moving);
      if (!r.collisions.empty()) {
        r.failure = Failure::kCollision;
        r.failure_detail = "touched " + r.collisions.front().object;
        ++d.n;
        break;
      }
    }
    if (!landing.landing()) settle.update(t_next_s, d.x.p_W);
  }
  r.wall_time_s = std::chrono::duration<double>(Clock::now() - loop_start).count();

  r.clearance_per_object = clearance.minima(moving);
  r.landing = landing.summary();
  r.estimate_rmse_m = estimation.rmse_m();
  r.sim_time_s = static_cast<double>(std::min(d.n, max_steps)) * dt_s;
  r.real_time_factor = r.wall_time_s > 0.0 ? r.sim_time_s / r.wall_time_s : 0.0;
  r.energy_wh = metrics.energy_J() / 3600.0;
  r.max_jerk_mps3 = metrics.jerk().max_mps3();
  r.mean_jerk_mps3 = metrics.jerk().mean_mps3();
  r.tracking_mean_m = metrics.tracking().mean();
  r.tracking_rmse_m = metrics.tracking().rms();
  r.tracking_max_m = metrics.tracking().max();
  r.yaw_rmse_rad = metrics.yaw().rms();
  r.control_step_us_mean = control.stepTime_us().mean();
  r.control_step_us_max = control.stepTime_us().max();
  if (r.failure == Failure::kNone) judge(s, settle.settled(), r);
  r.success = r.failure == Failure::kNone;
  return r;
}

FlightResult fly(const Scenario& s) { return fly(s, SharedFlightData{}); }

FlightResult flyReference(const Scenario& s, const planning::Trajectory& reference,
                          PlanningSummary plan) {
  return flyReference(s, reference, std::move(plan), SharedFlightData{});
}

}  // namespace uavsim::sim
