#include "sim/flight.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <numbers>

#include "control/cascade_controller.h"
#include "control/ekf_estimator.h"
#include "control/reactive_avoidance.h"
#include "planning/descent_trajectory.h"
#include "planning/trajectory.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/clearance/dynamic_clearance.h"
#include "sim/clearance/obstacle_motion.h"
#include "sim/flight_metrics.h"
#include "sim/mission_planner.h"
#include "sim/physics/ground_effect.h"
#include "sim/physics/motor_model.h"
#include "sim/physics/physics_world.h"
#include "sim/physics/wind_field.h"
#include "sim/scenario/load_error.h"
#include "sim/sensors/gps_sensor.h"
#include "sim/sensors/imu_sensor.h"
#include "sim/sensors/obstacle_sensor.h"
#include "sim/sensors/random_streams.h"
#include "sim/world_physics.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Beyond these the state is not a flight any more but a numerical blow-up.
constexpr double kDivergedSpeed_mps = 100.0;
constexpr double kDivergedRate_radps = 200.0;
constexpr double kDivergedDistance_m = 1.0e4;

// Landing: the vehicle hovers this long at the approach point before the descent, the
// descent's reference ends this far below the touchdown height (so that the vehicle meets the
// pad at the descent speed), and the flight goes on this long after touchdown, motors off, to
// show that the vehicle rests on the pad.
constexpr double kApproachHold_s = 1.0;
constexpr double kDescentOvershoot_m = 0.3;
constexpr double kAfterTouchdown_s = 1.0;
constexpr double kFinalWindow_s = 2.0;  // of final_horizontal/vertical_rmse_m

control::VehicleConfig controlConfig(const VehicleParams& v) {
  control::VehicleConfig c;
  c.mass_kg = v.mass_kg;
  c.inertia_diag_kgm2 = v.inertia_diag_kgm2;
  c.gravity_mps2 = control::kStandardGravity_mps2;
  c.arm_length_m = v.arm_length_m;
  c.km_over_kf_m = v.kmOverKf_m();
  c.min_rotor_thrust_N = v.min_rotor_thrust_N;
  c.max_rotor_thrust_N = v.max_rotor_thrust_N;
  return c;
}

// Roll, pitch, yaw (z-y-x) of R_WB.
Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

double wrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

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

control::EkfParams ekfParams(const SensorParams& sensors) {
  control::EkfParams p;
  p.gyro_noise_radps = sensors.imu.gyro_noise_radps;
  p.accel_noise_mps2 = sensors.imu.accel_noise_mps2;
  p.gyro_bias_walk = sensors.imu.gyro_bias_walk;
  p.accel_bias_walk = sensors.imu.accel_bias_walk;
  // The vehicle starts at a surveyed point, at rest: its initial state is well known.
  p.initial_position_sigma_m = std::max(0.01, sensors.gps.sigma_m);
  p.initial_velocity_sigma_mps = 0.05;
  p.initial_gyro_bias_sigma_radps = 0.003;  // the gyros are calibrated at rest before take-off
  return p;
}

// The dynamic obstacles of a flight: their motions, their kinematic bodies in Bullet and
// their exact clearance.
struct MovingObstacles {
  std::vector<ObstacleMotion> motions;
  std::vector<int> body_ids;  // in the PhysicsWorld
  std::vector<Eigen::Isometry3d> poses_W;
  std::vector<TrackedTruth> truths;  // for the obstacle sensor
  DynamicClearance clearance;

  MovingObstacles(const Scenario& s, PhysicsWorld& physics)
      : clearance(s.disturbances.dynamic_obstacles, s.vehicle.collision_radius_m) {
    const auto& list = s.disturbances.dynamic_obstacles;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const DynamicObstacle& o = list[i];
      motions.emplace_back(o, s.sim.max_time_s, streamSeed(s.sim.seed, "obstacle:" + o.name));
      const Eigen::Vector3d p0_W = motions.back().p_W(0.0);
      const int id = o.shape == DynamicObstacleShape::kSphere
                         ? physics.addStaticSphere(o.name, "bird", o.radius_m, p0_W)
                         : physics.addStaticBox(o.name, "ground_vehicle", o.size_m,
                                                Eigen::Isometry3d(Eigen::Translation3d(p0_W)));
      physics.setSolid(id, false);  // a collision ends the run; only its depth matters
      body_ids.push_back(id);
      poses_W.push_back(Eigen::Isometry3d::Identity());
      truths.push_back({p0_W, clearance.boundingRadius_m(static_cast<int>(i))});
    }
  }

  bool empty() const { return motions.empty(); }

  // Every obstacle to its pose at t, in Bullet too.
  void moveTo(double t_s, PhysicsWorld& physics) {
    for (std::size_t i = 0; i < motions.size(); ++i) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = motions[i].p_W(t_s);
      X.linear() = Eigen::AngleAxisd(motions[i].yaw_rad(t_s), Eigen::Vector3d::UnitZ()).matrix();
      poses_W[i] = X;
      truths[i].p_W = X.translation();
      physics.setPose(body_ids[i], X);
    }
  }

  bool isBody(int physics_id) const {
    return std::find(body_ids.begin(), body_ids.end(), physics_id) != body_ids.end();
  }
};

std::optional<double> smaller(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  return std::min(*a, *b);
}

// During the final descent: the contact that is the touchdown, the pad's or the ground's
// (then off the pad), if any. Another object's contact is left to the collision check.
const Contact* landingContact(const PhysicsWorld& physics, const LandingPad& pad) {
  const Contact* found = nullptr;
  for (const Contact& c : physics.contacts()) {
    if (c.object == pad.name) return &c;
    if (c.object == "ground") found = &c;
  }
  return found;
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

  // A landing appends the final descent from where the given reference ends.
  const bool landing = s.mission.type == MissionType::kLand;
  const LandingPad* pad = landing ? s.world.findPad(s.mission.pad) : nullptr;
  std::optional<planning::DescentTrajectory> descent;
  std::optional<planning::ChainedTrajectory> chained;
  double descent_start_s = std::numeric_limits<double>::infinity();
  if (landing) {
    if (pad == nullptr) throw LoadError(s.file, 0, 0, "no landing pad '" + s.mission.pad + "'");
    const planning::TrajectorySample top = reference.sample(reference.duration_s());
    const double touchdown_z_m = pad->position_W.z() + s.vehicle.collision_radius_m;
    descent.emplace(top.p_W, std::min(top.p_W.z(), touchdown_z_m - kDescentOvershoot_m),
                    kApproachHold_s, top.yaw_rad, s.mission.descent_speed_mps,
                    std::min(s.trajectory.max_accel_mps2, 1.0), s.trajectory.max_jerk_mps3);
    chained.emplace(reference, *descent);
    descent_start_s = reference.duration_s() + descent->descentStart_s();
    r.landing = LandingSummary{pad->name, {}, {}, {}, {}, false};
  }
  const planning::Trajectory& track =
      landing ? static_cast<const planning::Trajectory&>(*chained) : reference;

  // Model: the vehicle starts at rest at the start, rotors at hover speed.
  const double dt_s = 1.0 / s.sim.physics_hz;
  const int control_every = s.sim.physics_hz / s.sim.control_hz;
  const double control_dt_s = dt_s * control_every;
  RigidState x0;
  x0.p_W = s.mission.start_W;
  x0.v_W.setZero();
  x0.q_WB.setIdentity();
  x0.omega_B.setZero();
  PhysicsWorld physics(s.vehicle, s.world.ground_height_m, x0, dt_s);
  MotorModel motors(s.vehicle, dt_s);
  motors.reset(motors.hoverSpeed_radps());
  control::CascadeController controller(s.controller.gains, controlConfig(s.vehicle));
  WindField wind(s.disturbances.wind, s.world.ground_height_m, dt_s,
                 streamSeed(s.sim.seed, "wind"));
  addWorldToPhysics(s.world, physics);
  const GroundEffect ground_effect = groundEffectOf(s.vehicle, s.world);
  MovingObstacles moving(s, physics);
  std::unique_ptr<ClearanceMonitor::Geometry> own_geometry;
  if (!shared.clearance) own_geometry = std::make_unique<ClearanceMonitor::Geometry>(s.world);
  const ClearanceMonitor::Geometry& geometry = shared.clearance ? *shared.clearance : *own_geometry;
  ClearanceMonitor clearance(geometry, s.vehicle.collision_radius_m);

  // Sensing: the controller sees the truth or the EKF's fusion of IMU and GPS; the reactive
  // layer sees the obstacles through the obstacle sensor, placed on that same estimate.
  const bool use_ekf = s.controller.estimator == Estimator::kEkf;
  ImuSensor imu(s.disturbances.sensors.imu, streamSeed(s.sim.seed, "imu"));
  GpsSensor gps(s.disturbances.sensors.gps, streamSeed(s.sim.seed, "gps"));
  control::EkfEstimator ekf(ekfParams(s.disturbances.sensors),
                            {x0.p_W, x0.v_W, x0.q_WB, x0.omega_B});
  // A fix with no noise at all still needs a variance for the filter.
  const double gps_sigma_m = std::max(s.disturbances.sensors.gps.sigma_m, 1e-4);
  ErrorStats estimate_error;
  const bool reactive = s.controller.reactive && !moving.empty();
  ObstacleSensor obstacle_sensor(s.disturbances.sensors.obstacles,
                                 streamSeed(s.sim.seed, "obstacle_sensor"));
  control::ReactiveParams reactive_params;
  reactive_params.safety_radius_m = s.controller.avoidance.safety_radius_m;
  reactive_params.horizon_s = s.controller.avoidance.horizon_s;
  reactive_params.max_offset_m = s.controller.avoidance.max_offset_m;
  reactive_params.max_speed_mps = s.controller.avoidance.max_speed_mps;
  reactive_params.max_accel_mps2 = s.controller.avoidance.max_accel_mps2;
  reactive_params.vehicle_radius_m = s.vehicle.collision_radius_m;
  reactive_params.vertical_dodge = s.controller.avoidance.vertical;
  // The reactive layer's view of the static world: its own monitor, whose minima nobody reads.
  ClearanceMonitor probe(geometry, s.vehicle.collision_radius_m);
  if (reactive) {
    reactive_params.static_clearance = [&probe](const Eigen::Vector3d& p_W) {
      return probe.query(p_W, 0.0).clearance_m.value_or(std::numeric_limits<double>::infinity());
    };
  }
  control::ReactiveAvoidance avoidance(reactive_params);

  ErrorStats tracking;
  ErrorStats yaw_error;
  ErrorStats control_us;
  // Sample k of a rate falls on step ceil(k physics_hz / rate), in integers: summing a
  // floating period drifts and, now and then, skips a step (an 11 ms gap at 100 Hz).
  const auto stepOfSample = [&](std::int64_t k, int rate_hz) {
    return (k * s.sim.physics_hz + rate_hz - 1) / rate_hz;
  };
  std::int64_t log_samples = 0;
  std::int64_t clearance_samples = 0;
  JerkEstimator jerk(1.0 / s.sim.log_hz);
  double energy_J = 0.0;
  double settled_s = 0.0;
  std::optional<double> last_clearance_m;
  Eigen::Vector4d thrust_cmd_N = motors.thrust_N();
  planning::TrajectorySample ref = track.sample(0.0);
  bool settled = false;
  bool descending = false;
  std::optional<double> touchdown_s;
  // (time, horizontal error^2, vertical error^2) of the control steps in the final window.
  std::deque<Eigen::Vector3d> final_errors;
  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(s.sim.max_time_s / dt_s));
  const auto loop_start = Clock::now();

  std::int64_t n = 0;
  RigidState x = physics.state();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // over the last step, for the IMU
  for (; n <= max_steps; ++n) {
    const double t_s = static_cast<double>(n) * dt_s;
    if (!moving.empty()) moving.moveTo(t_s, physics);

    // Sensors sample the true state at t.
    if (use_ekf) {
      if (const std::optional<ImuSample> m = imu.update(t_s, x.q_WB, x.omega_B, a_W)) {
        ekf.predict(m->omega_B, m->f_B, m->dt_s);
      }
      if (const std::optional<GpsFix> fix = gps.update(t_s, x.p_W)) {
        ekf.correctPosition(fix->p_W, gps_sigma_m, fix->t_measured_s);
      }
    }
    const control::VehicleState estimate =
        use_ekf ? ekf.estimate() : control::VehicleState{x.p_W, x.v_W, x.q_WB, x.omega_B};
    if (reactive) obstacle_sensor.update(t_s, x.p_W, estimate.p_W, moving.truths);

    // Wind, log and clearance sample the state at t, before this step moves it.
    const Eigen::Vector3d wind_W = wind.advance(t_s, x.p_W);
    if (n >= stepOfSample(clearance_samples, s.sim.clearance_hz)) {
      ++clearance_samples;
      last_clearance_m = clearance.query(x.p_W, t_s).clearance_m;
      if (!moving.empty()) {
        last_clearance_m =
            smaller(last_clearance_m, moving.clearance.query(x.p_W, moving.poses_W, t_s));
      }
    }
    if (n >= stepOfSample(log_samples, s.sim.log_hz)) {
      ++log_samples;
      LogRow row;
      row.t_s = t_s;
      row.p_W = x.p_W;
      row.v_W = x.v_W;
      row.rpy_rad = rollPitchYaw(x.q_WB);
      row.p_ref_W = ref.p_W;
      row.yaw_ref_rad = ref.yaw_rad;
      row.thrust_N = motors.thrust_N();
      row.wind_W = wind_W;
      row.clearance_m = last_clearance_m;
      r.log.push_back(row);
      if (!touchdown_s) jerk.addVelocity(x.v_W);  // the touchdown's impact is not a manoeuvre
    }
    if (settled || n == max_steps) break;
    if (touchdown_s && t_s + 1e-12 >= *touchdown_s + kAfterTouchdown_s) break;
    if (landing && !descending && t_s + 1e-12 >= descent_start_s) {
      // From here the pad and the ground are the goal, not hazards (the contract).
      descending = true;
      clearance.setIgnored(pad->name);
      if (s.world.ground_height_m) clearance.setIgnored("ground");
    }

    if (touchdown_s) {
      thrust_cmd_N.setZero();  // motors off
    } else if (n % control_every == 0) {
      ref = track.sample(t_s);
      control::ReferencePoint target{ref.p_W, ref.v_W, ref.a_W, ref.yaw_rad, ref.yaw_rate_radps};
      if (reactive) {
        target = avoidance.adjust(target, estimate.p_W, estimate.v_W, obstacle_sensor.tracks(),
                                  control_dt_s);
      }
      if (use_ekf) estimate_error.add((estimate.p_W - x.p_W).norm());
      const auto c0 = Clock::now();
      const control::ControlOutput u = controller.update(estimate, target, control_dt_s);
      control_us.add(std::chrono::duration<double, std::micro>(Clock::now() - c0).count());
      if (u.input_fault) {
        r.failure = Failure::kDiverged;
        r.failure_detail = "the controller was given a non-finite state or reference";
        break;
      }
      thrust_cmd_N = u.rotor_thrust_N;
      const Eigen::Vector3d e_W = x.p_W - ref.p_W;
      tracking.add(e_W.norm());
      if (landing) {
        final_errors.emplace_back(t_s, e_W.head<2>().squaredNorm(), e_W.z() * e_W.z());
        while (final_errors.front().x() < t_s - kFinalWindow_s - 1e-9) final_errors.pop_front();
      }
      const double e_yaw = wrapAngle(rollPitchYaw(x.q_WB).z() - ref.yaw_rad);
      yaw_error.add(std::abs(e_yaw));
    }

    motors.step(thrust_cmd_N);
    physics.setRotorThrustFactors(ground_effect.factors(x.p_W, x.q_WB));
    const Eigen::Vector3d v_before_W = x.v_W;
    physics.step(motors.speed_radps(), wind_W);
    energy_J += (motors.mechanicalPower_W() + s.vehicle.avionics_power_W) * dt_s;
    x = physics.state();
    const double t_next_s = t_s + dt_s;
    a_W = (x.v_W - v_before_W) / dt_s;
    // First: nothing below may be asked of a state that is no longer a flight.
    if (const std::string why = divergence(x); !why.empty()) {
      r.failure = Failure::kDiverged;
      r.failure_detail = why;
      ++n;
      break;
    }

    if (touchdown_s) {
      // Resting on the pad, motors off: only a blow-up still counts.
    } else if (descending && !physics.contacts().empty() && landingContact(physics, *pad)) {
      const Contact& c = *landingContact(physics, *pad);
      touchdown_s = t_next_s;
      LandingSummary& l = *r.landing;
      l.touchdown_time_s = t_next_s;
      l.touchdown_speed_mps = v_before_W.norm();
      l.offset_m = x.p_W.head<2>() - pad->position_W.head<2>();
      l.position_error_m = l.offset_m->norm();
      const Eigen::Vector2d offset = (x.p_W.head<2>() - pad->position_W.head<2>()).cwiseAbs();
      l.on_pad = c.object == pad->name && (offset.array() <= 0.5 * pad->size_m.array()).all();
      if (!final_errors.empty()) {
        double h2 = 0.0, v2 = 0.0;
        for (const Eigen::Vector3d& e : final_errors) h2 += e.y(), v2 += e.z();
        const double count = static_cast<double>(final_errors.size());
        r.final_horizontal_rmse_m = std::sqrt(h2 / count);
        r.final_vertical_rmse_m = std::sqrt(v2 / count);
      }
    } else if (!physics.contacts().empty()) {
      // Bullet saw the contact; FCL measures it (exact depth) at this very instant. A
      // non-solid obstacle Bullet reports up to its contact tolerance early: the overlap,
      // and so the collision, begins a step or so later. A solid one (ground, pad) stops
      // the vehicle at its surface, so touching it is the collision.
      clearance.query(x.p_W, t_next_s);
      const Contact& c = physics.contacts().front();
      if (!moving.empty() && moving.isBody(c.object_id)) {
        moving.moveTo(t_next_s, physics);
        moving.clearance.query(x.p_W, moving.poses_W, t_next_s);
      }
      if (!clearance.collisions().empty() || !moving.clearance.collisions().empty()) {
        r.collisions = clearance.collisions();
        for (const CollisionEvent& e : moving.clearance.collisions()) r.collisions.push_back(e);
      } else if (physics.staticObject(c.object_id).solid) {
        r.collisions.push_back({std::string(c.object), t_next_s, c.p_W, std::max(0.0, c.depth_m)});
      }
      if (!r.collisions.empty()) {
        r.failure = Failure::kCollision;
        r.failure_detail = "touched " + r.collisions.front().object;
        ++n;
        break;
      }
    }
    if (landing) continue;
    // Settled: the reference has ended and the vehicle stayed within tolerance.
    const bool at_goal = t_next_s >= reference.duration_s() &&
                         (x.p_W - s.mission.goal_W).norm() <= s.success.goal_tolerance_m;
    settled_s = at_goal ? settled_s + dt_s : 0.0;
    settled = at_goal && settled_s + 1e-12 >= s.success.settle_time_s;
  }
  r.wall_time_s = std::chrono::duration<double>(Clock::now() - loop_start).count();
  for (const ObjectClearance& c : clearance.clearances()) {
    if (std::isfinite(c.min_m)) r.clearance_per_object.push_back(c);
  }
  for (const ObjectClearance& c : moving.clearance.clearances()) {
    if (std::isfinite(c.min_m)) r.clearance_per_object.push_back(c);
  }
  if (use_ekf) r.estimate_rmse_m = estimate_error.rms();
  r.sim_time_s = static_cast<double>(std::min(n, max_steps)) * dt_s;
  r.real_time_factor = r.wall_time_s > 0.0 ? r.sim_time_s / r.wall_time_s : 0.0;

  r.energy_wh = energy_J / 3600.0;
  r.max_jerk_mps3 = jerk.max_mps3();
  r.mean_jerk_mps3 = jerk.mean_mps3();
  r.tracking_mean_m = tracking.mean();
  r.tracking_rmse_m = tracking.rms();
  r.tracking_max_m = tracking.max();
  r.yaw_rmse_rad = yaw_error.rms();
  r.control_step_us_mean = control_us.mean();
  r.control_step_us_max = control_us.max();

  if (r.failure == Failure::kNone) {
    const ObjectClearance* closest = r.minClearance();
    if (closest && closest->min_m < s.success.min_clearance_m) {
      r.failure = Failure::kClearance;
      r.failure_detail = "came within " + std::to_string(closest->min_m) + " m of " + closest->name;
    } else if (landing) {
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
  r.success = r.failure == Failure::kNone;
  return r;
}

FlightResult fly(const Scenario& s) { return fly(s, SharedFlightData{}); }

FlightResult flyReference(const Scenario& s, const planning::Trajectory& reference,
                          PlanningSummary plan) {
  return flyReference(s, reference, std::move(plan), SharedFlightData{});
}

}  // namespace uavsim::sim
