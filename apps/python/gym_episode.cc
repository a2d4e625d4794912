#include "apps/python/gym_episode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include "sim/physics/euler_angles.h"

namespace uavsim::python {
namespace {

// The scales observations are divided by, so that a flight's values lie mostly in [-1, 1].
constexpr double kSpeedScale_mps = 5.0;
constexpr double kRateScale_radps = 5.0;
constexpr double kFarScale_m = 10.0;
constexpr double kNearScale_m = 1.0;
constexpr double kLandingScale_m = 5.0;
// The state the flight calls diverged (sim/flight/flight.cc) bounds the observation.
constexpr double kMaxSpeed_mps = 100.0;
constexpr double kMaxRate_radps = 200.0;
constexpr double kYawStep_rad = std::numbers::pi / 2.0;
constexpr double kSuccessReward = 10.0;
constexpr double kFailureReward = -10.0;

const char* taskName(GymTask task) {
  switch (task) {
    case GymTask::kGoto:
      return "goto";
    case GymTask::kHover:
      return "hover";
    case GymTask::kLanding:
      return "landing";
    case GymTask::kAvoid:
      return "avoid";
  }
  return "?";
}

void requireMission(GymTask task, const sim::Scenario& s) {
  const bool land = s.mission.type == sim::MissionType::kLand;
  if ((task == GymTask::kLanding) != land) {
    throw std::invalid_argument(std::string("the ") + taskName(task) + " task needs " +
                                (land ? "a goto mission" : "a land mission") + "; " + s.file +
                                " has " + (land ? "a land mission" : "none"));
  }
  if (task == GymTask::kAvoid && !s.disturbances.sensors.range) {
    throw std::invalid_argument("the avoid task observes the range sensor: " + s.file +
                                " needs disturbances.sensors.range");
  }
}

std::size_t beamsOf(const sim::Scenario& s) {
  return s.disturbances.sensors.range
             ? static_cast<std::size_t>(s.disturbances.sensors.range->beamCount())
             : 0;
}

// Where the task measures its error to, fixed for the episode: the goal, or for a landing the
// vehicle's centre resting on the pad.
Eigen::Vector3d goalOf(const sim::Scenario& s) {
  if (s.mission.type != sim::MissionType::kLand) return s.mission.goal_W;
  const sim::LandingPad* pad = s.world.findPad(s.mission.pad);
  if (pad == nullptr) throw std::invalid_argument("no landing pad '" + s.mission.pad + "'");
  return pad->position_W + Eigen::Vector3d(0.0, 0.0, s.vehicle.collision_radius_m);
}

float scaled(double value, std::size_t i, const ObservationLayout& l) {
  if (!std::isfinite(value)) return 0.0f;
  return static_cast<float>(std::clamp(value / l.scale[i], l.low[i], l.high[i]));
}

}  // namespace

ActionScale actionScale(GymAction mode, const sim::Scenario& s, double position_step_m) {
  ActionScale a;
  a.mode = mode;
  const double max_rotor_N = s.vehicle.max_rotor_thrust_N;
  const double min_rotor_N = s.vehicle.min_rotor_thrust_N;
  switch (mode) {
    case GymAction::kPosition:
      a.names = {"dx_m", "dy_m", "dz_m", "dyaw_rad"};
      a.high = Eigen::Vector4d(position_step_m, position_step_m, position_step_m, kYawStep_rad);
      a.low = -a.high;
      break;
    case GymAction::kRates: {
      // The rates the cascade's attitude loop commands at most.
      const Eigen::Vector3d& max_rate = s.controller.gains.attitude.output_limit;
      a.names = {"collective_N", "p_radps", "q_radps", "r_radps"};
      a.low = Eigen::Vector4d(4.0 * min_rotor_N, -max_rate.x(), -max_rate.y(), -max_rate.z());
      a.high = Eigen::Vector4d(4.0 * max_rotor_N, max_rate.x(), max_rate.y(), max_rate.z());
      break;
    }
    case GymAction::kRotorThrusts:
      a.names = {"thrust_1_N", "thrust_2_N", "thrust_3_N", "thrust_4_N"};
      a.low = Eigen::Vector4d::Constant(min_rotor_N);
      a.high = Eigen::Vector4d::Constant(max_rotor_N);
      break;
  }
  return a;
}

ObservationLayout observationLayout(GymTask task, const sim::Scenario& s) {
  requireMission(task, s);
  ObservationLayout l;
  const auto add = [&](const std::string& name, double scale, double bound) {
    l.names.push_back(name);
    l.scale.push_back(scale);
    l.low.push_back(-bound / scale);
    l.high.push_back(bound / scale);
  };
  // A position difference within the world: its largest extent and the out-of-bounds margin.
  const Eigen::Vector3d extent_m = s.world.bounds.max_W - s.world.bounds.min_W;
  const double far_m = extent_m.maxCoeff() + 2.0 * sim::kOutOfBoundsMargin_m;
  const char* const axes[] = {"x", "y", "z"};
  const auto addVector = [&](const std::string& prefix, const std::string& unit, double scale,
                             double bound) {
    for (const char* axis : axes) add(prefix + axis + unit, scale, bound);
  };
  switch (task) {
    case GymTask::kGoto:
      addVector("goal_d", "_m", kFarScale_m, far_m);
      addVector("ref_d", "_m", kNearScale_m, far_m);
      addVector("ref_v", "_mps", kSpeedScale_mps, kMaxSpeed_mps);
      break;
    case GymTask::kHover:
      addVector("goal_d", "_m", kNearScale_m, far_m);
      break;
    case GymTask::kLanding:
      addVector("pad_d", "_m", kLandingScale_m, far_m);
      break;
    case GymTask::kAvoid:
      addVector("goal_d", "_m", kFarScale_m, far_m);
      break;
  }
  add("height_m", kFarScale_m, far_m);
  addVector("v", "_mps", kSpeedScale_mps, kMaxSpeed_mps);
  for (const char* c : {"qw", "qx", "qy", "qz"}) add(c, 1.0, 1.0);
  addVector("omega_", "_radps", kRateScale_radps, kMaxRate_radps);
  for (int i = 1; i <= 4; ++i) add("last_action_" + std::to_string(i), 1.0, 1.0);
  if (task == GymTask::kAvoid) {
    const double max_range_m = s.disturbances.sensors.range->max_range_m;
    for (std::size_t i = 0; i < beamsOf(s); ++i) {
      l.names.push_back("range_" + std::to_string(i) + "_m");
      l.scale.push_back(max_range_m);
      l.low.push_back(0.0);
      l.high.push_back(1.0);
    }
  }
  return l;
}

GymEpisode::GymEpisode(const Options& options, const sim::Scenario& base)
    : options_(options),
      layout_(observationLayout(options.task, base)),
      beams_(options.task == GymTask::kAvoid ? beamsOf(base) : 0),
      scale_(actionScale(options.action, base, options.position_step_m)) {}

void GymEpisode::reset(sim::Scenario scenario, std::shared_ptr<const sim::WorldModel> world) {
  requireMission(options_.task, scenario);
  if (options_.task == GymTask::kAvoid && beamsOf(scenario) != beams_) {
    throw std::invalid_argument("this episode's range sensor has " +
                                std::to_string(beamsOf(scenario)) + " beams, the observation " +
                                std::to_string(beams_) +
                                ": a variation may not change the beam count");
  }
  goal_W_ = goalOf(scenario);
  ground_m_ = scenario.world.ground_height_m.value_or(scenario.world.bounds.min_W.z());
  scale_ = actionScale(options_.action, scenario, options_.position_step_m);
  flight_.reset();  // the old flight refers to its own scenario: gone before the new is built
  flight_ = std::make_unique<SteppedFlight>(std::move(scenario), std::move(world));
  last_action_.setZero();
  reward_ = 0.0;
}

Eigen::Vector3d GymEpisode::target_W() const {
  return options_.task == GymTask::kGoto ? flight_->data().ref.p_W : goal_W_;
}

void GymEpisode::step(const float* action) {
  if (!flight_) throw std::logic_error("call reset() before step()");
  if (flight_->ended()) {
    throw std::logic_error("the episode has ended (terminated or truncated): call reset()");
  }
  Eigen::Vector4d a;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument("action[" + std::to_string(i) + "] is " +
                                  std::to_string(action[i]) + ": an action is 4 finite numbers");
    }
    a[i] = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
  }
  const Eigen::Vector4d u =
      scale_.low + (0.5 * (a.array() + 1.0) * (scale_.high - scale_.low).array()).matrix();
  const sim::FlightData& d = flight_->data();
  sim::ExternalCommand c;
  switch (options_.action) {
    case GymAction::kPosition:
      c.kind = sim::ExternalCommand::Kind::kPosition;
      c.target.p_W = d.estimate.p_W + u.head<3>();
      c.target.yaw_rad = sim::yawOf(d.estimate.q_WB) + u[3];
      break;
    case GymAction::kRates:
      c.kind = sim::ExternalCommand::Kind::kRates;
      c.collective_N = u[0];
      c.omega_B_radps = u.tail<3>();
      break;
    case GymAction::kRotorThrusts:
      c.kind = sim::ExternalCommand::Kind::kRotorThrusts;
      c.rotor_thrust_N = u;
      break;
  }
  last_action_ = a;
  const double dt_s = 1.0 / flight_->scenario().sim.control_hz;
  reward_ = 0.0;
  for (int k = 0; k < options_.action_repeat && !flight_->ended(); ++k) {
    const double goal_before_m = (goal_W_ - d.x.p_W).norm();
    flight_->step(c);
    double r = 0.0;
    if (options_.task == GymTask::kAvoid) {
      const double clearance_m = d.clearance_m.value_or(std::numeric_limits<double>::infinity());
      r = goal_before_m - (goal_W_ - d.x.p_W).norm() -
          dt_s * std::max(0.0, 1.0 - clearance_m / kNearScale_m);
    } else {
      const double scale_m = options_.task == GymTask::kLanding ? kLandingScale_m : kNearScale_m;
      r = dt_s * std::max(-1.0, 1.0 - (d.x.p_W - target_W()).norm() / scale_m);
    }
    reward_ += std::isfinite(r) ? r : 0.0;  // a diverged state: the failure term says it
  }
  if (flight_->ended()) {
    if (success()) {
      reward_ += kSuccessReward;
    } else if (terminated()) {
      reward_ += kFailureReward;
    }
  }
}

void GymEpisode::observe(float* out) const {
  if (!flight_) throw std::logic_error("call reset() first");
  const sim::FlightData& d = flight_->data();
  const bool truth = !options_.estimate;
  const Eigen::Vector3d p = truth ? d.x.p_W : d.estimate.p_W;
  const Eigen::Vector3d v = truth ? d.x.v_W : d.estimate.v_W;
  Eigen::Quaterniond q = truth ? d.x.q_WB : d.estimate.q_WB;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one of the two quaternions of an attitude
  const Eigen::Vector3d w = truth ? d.x.omega_B : d.estimate.omega_B;
  std::size_t i = 0;
  const auto put = [&](double value) {
    out[i] = scaled(value, i, layout_);
    ++i;
  };
  const auto putVector = [&](const Eigen::Vector3d& x) {
    for (int k = 0; k < 3; ++k) put(x[k]);
  };
  switch (options_.task) {
    case GymTask::kGoto:
      putVector(goal_W_ - p);
      putVector(d.ref.p_W - p);
      putVector(d.ref.v_W);
      break;
    case GymTask::kHover:
    case GymTask::kLanding:
    case GymTask::kAvoid:
      putVector(goal_W_ - p);
      break;
  }
  put(p.z() - ground_m_);
  putVector(v);
  for (double c : {q.w(), q.x(), q.y(), q.z()}) put(c);
  putVector(w);
  for (int k = 0; k < 4; ++k) put(last_action_[k]);
  if (beams_ > 0) {
    const std::vector<sim::RangeReturn>* scan = flight_->flight().rangeScan();
    const double max_range_m = flight_->scenario().disturbances.sensors.range->max_range_m;
    for (std::size_t b = 0; b < beams_; ++b) {
      // Before the first scan, a dropout or nothing within range: the maximum range.
      const bool hit = scan && b < scan->size() && (*scan)[b].kind == sim::RangeReturn::Kind::kHit;
      put(hit ? (*scan)[b].range_m : max_range_m);
    }
  }
}

bool GymEpisode::success() const { return ended() && flight_->finalResult().success; }

const char* GymEpisode::failure() const {
  if (!ended()) return nullptr;
  const sim::FlightResult& r = flight_->finalResult();
  return r.failure == sim::Failure::kNone ? nullptr : sim::failureName(r.failure);
}

bool GymEpisode::terminated() const {
  if (!ended()) return false;
  const char* f = failure();
  return f == nullptr || std::string_view(f) != "timeout";
}

bool GymEpisode::truncated() const { return ended() && !terminated(); }

}  // namespace uavsim::python
