#include "planning/braking_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavsim::planning {

BrakingTrajectory::BrakingTrajectory(const Trajectory& path, double t0_s, double brake_s)
    : path_(path), t0_s_(t0_s), brake_s_(brake_s) {
  if (!(std::isfinite(t0_s) && std::isfinite(brake_s) && brake_s > 0.0)) {
    throw std::invalid_argument("BrakingTrajectory: needs a finite start and a brake time > 0");
  }
  stop_W_ = path_.sample(t0_s_ + 0.5 * brake_s_).p_W;
  // The arc length along the path's stretch it covers, sampled.
  constexpr int kSamples = 64;
  Eigen::Vector3d previous = path_.sample(t0_s_).p_W;
  for (int i = 1; i <= kSamples; ++i) {
    const Eigen::Vector3d p = path_.sample(t0_s_ + 0.5 * brake_s_ * i / kSamples).p_W;
    length_m_ += (p - previous).norm();
    previous = p;
  }
}

double BrakingTrajectory::brakeDuration_s(const Trajectory& path, double t0_s,
                                          const SpeedLimits& limits) {
  // The braking covers at most half its duration of the path's time; the longest it can
  // take at these limits bounds the stretch whose speeds matter.
  const double longest_s = 1.5 * limits.max_speed_mps / limits.max_accel_mps2 +
                           std::sqrt(6.0 * limits.max_speed_mps / limits.max_jerk_mps3);
  double v_max = 0.0;
  constexpr int kSamples = 32;
  for (int i = 0; i <= kSamples; ++i) {
    v_max = std::max(v_max, path.sample(t0_s + 0.5 * longest_s * i / kSamples).v_W.norm());
  }
  return std::max({kMinBrake_s, 1.5 * v_max / limits.max_accel_mps2,
                   std::sqrt(6.0 * v_max / limits.max_jerk_mps3)});
}

TrajectorySample BrakingTrajectory::sample(double t_s) const {
  const double x = std::clamp(t_s / brake_s_, 0.0, 1.0);
  // sigma(x) = t0 + brake (x - x^3 + x^4 / 2) and its derivatives in t.
  const double sigma = t0_s_ + brake_s_ * (x - x * x * x + 0.5 * x * x * x * x);
  const double rate = 1.0 - 3.0 * x * x + 2.0 * x * x * x;
  const double rate_dot = (-6.0 * x + 6.0 * x * x) / brake_s_;
  const TrajectorySample p = path_.sample(sigma);
  TrajectorySample out;
  out.p_W = p.p_W;
  out.v_W = p.v_W * rate;
  out.a_W = p.a_W * rate * rate + p.v_W * rate_dot;
  out.yaw_rad = p.yaw_rad;
  out.yaw_rate_radps = p.yaw_rate_radps * rate;
  return out;
}

}  // namespace uavsim::planning
