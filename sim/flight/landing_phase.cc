#include "sim/flight/landing_phase.h"

#include <algorithm>

#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

// During the final descent: the contact that is the touchdown, the pad's or the ground's
// (then off the pad), if any. Another object's contact is left to the collision check.
const Contact* landingContact(const std::vector<Contact>& contacts, const LandingPad& pad) {
  const Contact* found = nullptr;
  for (const Contact& c : contacts) {
    if (c.object == pad.name) return &c;
    if (c.object == "ground") found = &c;
  }
  return found;
}

}  // namespace

LandingPhase::LandingPhase(const Scenario& s, const planning::Trajectory& reference)
    : reference_(reference) {
  if (s.mission.type != MissionType::kLand) return;
  pad_ = s.world.findPad(s.mission.pad);
  if (pad_ == nullptr) throw LoadError(s.file, 0, 0, "no landing pad '" + s.mission.pad + "'");
  const planning::TrajectorySample top = reference.sample(reference.duration_s());
  const double touchdown_z_m = pad_->position_W.z() + s.vehicle.collision_radius_m;
  descent_.emplace(top.p_W, std::min(top.p_W.z(), touchdown_z_m - kDescentOvershoot_m),
                   kApproachHold_s, top.yaw_rad, s.mission.descent_speed_mps,
                   std::min(s.trajectory.max_accel_mps2, 1.0), s.trajectory.max_jerk_mps3);
  chained_.emplace(reference, *descent_);
  descent_start_s_ = reference.duration_s() + descent_->descentStart_s();
  summary_ = LandingSummary{pad_->name, {}, {}, {}, {}, false};
  phase_ = Phase::kApproach;
}

const planning::Trajectory& LandingPhase::track() const {
  if (chained_) return *chained_;
  return reference_;
}

void LandingPhase::advance(const FlightModel& /*model*/, FlightData& d, bool at_once) {
  if (phase_ != Phase::kApproach || (!at_once && d.t_s + 1e-12 < descent_start_s_)) return;
  // From here the pad and the ground are the goal, not hazards (the contract).
  phase_ = Phase::kDescending;
  d.descent_pad = pad_;
}

bool LandingPhase::finished(double t_s) const {
  return touchdown_s_ && t_s + 1e-12 >= *touchdown_s_ + kAfterTouchdown_s;
}

bool LandingPhase::touchdown(const FlightModel& /*model*/, const FlightData& d,
                             const Eigen::Vector3d& v_before_W, double t_next_s) {
  if (phase_ != Phase::kDescending) return false;
  const Contact* c = landingContact(d.contacts, *pad_);
  const RigidState& x = d.x;
  if (c == nullptr) return false;
  phase_ = Phase::kTouchedDown;
  touchdown_s_ = t_next_s;
  LandingSummary& l = *summary_;
  l.touchdown_time_s = t_next_s;
  l.touchdown_speed_mps = v_before_W.norm();
  l.offset_m = x.p_W.head<2>() - pad_->position_W.head<2>();
  l.position_error_m = l.offset_m->norm();
  const Eigen::Vector2d offset = (x.p_W.head<2>() - pad_->position_W.head<2>()).cwiseAbs();
  l.on_pad = c->object == pad_->name && (offset.array() <= 0.5 * pad_->size_m.array()).all();
  return true;
}

}  // namespace uavsim::sim
