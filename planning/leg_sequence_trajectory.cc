#include "planning/leg_sequence_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "planning/speed_profile.h"

namespace uavsim::planning {
namespace {

double wrapAngle(double a_rad) { return std::remainder(a_rad, 2.0 * 3.141592653589793); }

}  // namespace

LegSequenceTrajectory::LegSequenceTrajectory(std::vector<Leg> legs, const YawLimits& yaw_limits)
    : legs_(std::move(legs)), yaw_limits_(yaw_limits) {
  if (legs_.empty()) throw std::invalid_argument("LegSequenceTrajectory: no legs");
  double t_s = 0.0;
  for (const Leg& leg : legs_) {
    if (!leg.path || !(leg.hold_s >= 0.0)) {
      throw std::invalid_argument("LegSequenceTrajectory: a leg needs a path and a hold >= 0");
    }
    std::optional<SmoothSpeedProfile> turn;
    if (leg.hold_yaw_rad) {
      const double end_yaw = leg.path->sample(leg.path->duration_s()).yaw_rad;
      turn.emplace(std::abs(wrapAngle(*leg.hold_yaw_rad - end_yaw)), yaw_limits_.rate_radps,
                   yaw_limits_.accel_radps2, yaw_limits_.jerk_radps3);
    }
    start_s_.push_back(t_s);
    t_s += leg.path->duration_s() + std::max(leg.hold_s, turn ? turn->duration_s() : 0.0);
    departure_s_.push_back(t_s);
    turns_.push_back(std::move(turn));
    length_m_ += leg.path->length_m();
  }
}

double LegSequenceTrajectory::endYaw_rad(std::size_t k) const {
  const Leg& leg = legs_[k];
  return leg.hold_yaw_rad ? *leg.hold_yaw_rad : leg.path->sample(leg.path->duration_s()).yaw_rad;
}

TrajectorySample LegSequenceTrajectory::sample(double t_s) const {
  // The leg whose time holds t_s: the last that starts at or before it.
  const auto it = std::upper_bound(start_s_.begin(), start_s_.end(), t_s);
  const std::size_t k =
      it == start_s_.begin() ? 0 : static_cast<std::size_t>(it - start_s_.begin()) - 1;
  const Leg& leg = legs_[k];
  const double local_s = t_s - start_s_[k];
  if (local_s <= leg.path->duration_s() || !turns_[k]) return leg.path->sample(local_s);
  // The hold: at rest at the leg's end, turning to hold_yaw.
  TrajectorySample out = leg.path->sample(leg.path->duration_s());
  const double delta_rad = wrapAngle(*leg.hold_yaw_rad - out.yaw_rad);
  if (delta_rad == 0.0) return out;
  const SmoothSpeedProfile::Sample a = turns_[k]->sample(local_s - leg.path->duration_s());
  const double sign = delta_rad < 0.0 ? -1.0 : 1.0;
  out.yaw_rad = wrapAngle(out.yaw_rad + sign * a.s_m);
  out.yaw_rate_radps = sign * a.v_mps;
  return out;
}

}  // namespace uavsim::planning
