#include "planning/trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace uavsim::planning {

PolylineTrajectory::PolylineTrajectory(std::vector<Eigen::Vector3d> waypoints_W,
                                       const SpeedLimits& limits, double yaw_rad)
    : waypoints_W_(std::move(waypoints_W)), yaw_rad_(yaw_rad) {
  if (waypoints_W_.empty()) {
    throw std::invalid_argument("PolylineTrajectory: needs at least one waypoint");
  }
  start_times_s_.push_back(0.0);
  for (std::size_t k = 0; k + 1 < waypoints_W_.size(); ++k) {
    const double length = (waypoints_W_[k + 1] - waypoints_W_[k]).norm();
    profiles_.emplace_back(length, limits.max_speed_mps, limits.max_accel_mps2,
                           limits.max_jerk_mps3);
    length_m_ += length;
    start_times_s_.push_back(start_times_s_.back() + profiles_.back().duration_s());
  }
}

TrajectorySample PolylineTrajectory::sample(double t_s) const {
  TrajectorySample out;
  out.yaw_rad = yaw_rad_;
  if (profiles_.empty() || t_s <= 0.0) {
    out.p_W = waypoints_W_.front();
    return out;
  }
  if (t_s >= duration_s()) {
    out.p_W = waypoints_W_.back();
    return out;
  }
  // Segment k covers [start_times_s_[k], start_times_s_[k + 1]).
  const auto it = std::upper_bound(start_times_s_.begin(), start_times_s_.end(), t_s);
  const std::size_t k = static_cast<std::size_t>(it - start_times_s_.begin()) - 1;
  const Eigen::Vector3d delta = waypoints_W_[k + 1] - waypoints_W_[k];
  const double length = delta.norm();
  const Eigen::Vector3d direction =
      length > 0.0 ? Eigen::Vector3d(delta / length) : Eigen::Vector3d::Zero();
  const SmoothSpeedProfile::Sample s = profiles_[k].sample(t_s - start_times_s_[k]);
  out.p_W = waypoints_W_[k] + direction * s.s_m;
  out.v_W = direction * s.v_mps;
  out.a_W = direction * s.a_mps2;
  return out;
}

}  // namespace uavsim::planning
