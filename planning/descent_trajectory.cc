#include "planning/descent_trajectory.h"

#include <cmath>
#include <stdexcept>

namespace uavsim::planning {
namespace {

double descentLength(const Eigen::Vector3d& top_W, double bottom_z_m) {
  if (!top_W.allFinite() || !std::isfinite(bottom_z_m) || bottom_z_m > top_W.z()) {
    throw std::invalid_argument("DescentTrajectory: the bottom must be finite and below the top");
  }
  return top_W.z() - bottom_z_m;
}

}  // namespace

DescentTrajectory::DescentTrajectory(const Eigen::Vector3d& top_W, double bottom_z_m, double hold_s,
                                     double yaw_rad, double descent_speed_mps,
                                     double max_accel_mps2, double max_jerk_mps3)
    : top_W_(top_W),
      hold_s_(hold_s),
      yaw_rad_(yaw_rad),
      profile_(descentLength(top_W, bottom_z_m), descent_speed_mps, max_accel_mps2, max_jerk_mps3) {
  if (!(hold_s >= 0.0) || !std::isfinite(hold_s)) {
    throw std::invalid_argument("DescentTrajectory: the hold must be a finite time >= 0");
  }
}

TrajectorySample DescentTrajectory::sample(double t_s) const {
  TrajectorySample out;
  out.yaw_rad = yaw_rad_;
  const SmoothSpeedProfile::Sample s = profile_.sample(t_s - hold_s_);
  out.p_W = top_W_ - Eigen::Vector3d::UnitZ() * s.s_m;
  out.v_W = -Eigen::Vector3d::UnitZ() * s.v_mps;
  out.a_W = -Eigen::Vector3d::UnitZ() * s.a_mps2;
  return out;
}

TrajectorySample ChainedTrajectory::sample(double t_s) const {
  const double split_s = first_.duration_s();
  return t_s < split_s ? first_.sample(t_s) : second_.sample(t_s - split_s);
}

}  // namespace uavsim::planning
