#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "planning/speed_profile.h"
#include "planning/trajectory.h"

namespace uavsim::planning {

// Legs flown one after the other, each rest to rest, with a hold after each: the vehicle stays
// at the leg's end for hold_s, turning in place to hold_yaw when one is given (a
// SmoothSpeedProfile in angle within the yaw limits; the hold lasts at least the turn). The next
// leg must start where the last one ends, at the yaw the hold ends with: continuity is the
// caller's (a waypoint mission plans each leg from its predecessor's end).
class LegSequenceTrajectory final : public Trajectory {
 public:
  struct Leg {
    std::shared_ptr<const Trajectory> path;  // shared: a patrol's laps fly the same legs
    double hold_s = 0.0;
    std::optional<double> hold_yaw_rad;
  };
  struct YawLimits {
    double rate_radps = 1.0;
    double accel_radps2 = 2.0;
    double jerk_radps3 = 10.0;
  };
  // Throws std::invalid_argument for no legs, a leg without a path or a negative hold.
  LegSequenceTrajectory(std::vector<Leg> legs, const YawLimits& yaw_limits);

  TrajectorySample sample(double t_s) const override;
  double duration_s() const override { return departure_s_.back(); }
  double length_m() const override { return length_m_; }

  std::size_t legCount() const { return legs_.size(); }
  // When leg k reaches its end (at rest) and when its hold ends (the next leg starts).
  double arrival_s(std::size_t k) const { return start_s_[k] + legs_[k].path->duration_s(); }
  double departure_s(std::size_t k) const { return departure_s_[k]; }
  // The yaw the vehicle has when leg k's hold ends.
  double endYaw_rad(std::size_t k) const;

 private:
  std::vector<Leg> legs_;
  std::vector<double> start_s_;                           // leg k starts at [k]
  std::vector<double> departure_s_;                       // and its hold ends at [k]
  std::vector<std::optional<SmoothSpeedProfile>> turns_;  // the hold's turn in place
  YawLimits yaw_limits_;
  double length_m_ = 0.0;
};

}  // namespace uavsim::planning
