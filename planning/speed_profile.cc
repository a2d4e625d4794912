#include "planning/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uavsim::planning {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

SmoothSpeedProfile::SmoothSpeedProfile(double length_m, double max_speed_mps, double max_accel_mps2,
                                       double max_jerk_mps3)
    : length_m_(length_m) {
  if (!(length_m >= 0.0) || !std::isfinite(length_m)) {
    throw std::invalid_argument("SmoothSpeedProfile: length must be finite and >= 0");
  }
  if (!(max_speed_mps > 0.0) || !(max_accel_mps2 > 0.0) || !(max_jerk_mps3 > 0.0)) {
    throw std::invalid_argument(
        "SmoothSpeedProfile: speed, acceleration and jerk limits must be > 0");
  }
  if (length_m == 0.0) return;
  // A pulse of duration T reaching speed v has peak acceleration 2v/T and peak jerk
  // 2 pi v / T^2; it covers v T / 2. Both pulses together cover v T <= L.
  const auto rampFor = [&](double v) {
    return std::max(2.0 * v / max_accel_mps2, std::sqrt(kTwoPi * v / max_jerk_mps3));
  };
  const double v_accel = std::sqrt(length_m * max_accel_mps2 / 2.0);
  const double v_jerk = std::pow(length_m / std::sqrt(kTwoPi / max_jerk_mps3), 2.0 / 3.0);
  peak_speed_mps_ = std::min({max_speed_mps, v_accel, v_jerk});
  ramp_s_ = rampFor(peak_speed_mps_);
  cruise_s_ = std::max(0.0, (length_m - peak_speed_mps_ * ramp_s_) / peak_speed_mps_);
}

double SmoothSpeedProfile::peakAccel_mps2() const {
  return ramp_s_ > 0.0 ? 2.0 * peak_speed_mps_ / ramp_s_ : 0.0;
}

double SmoothSpeedProfile::peakJerk_mps3() const {
  return ramp_s_ > 0.0 ? kTwoPi * peak_speed_mps_ / (ramp_s_ * ramp_s_) : 0.0;
}

SmoothSpeedProfile::Sample SmoothSpeedProfile::ramp(double t) const {
  const double a_peak = peakAccel_mps2();
  const double w = kTwoPi / ramp_s_;
  return {0.5 * a_peak * (0.5 * t * t + (std::cos(w * t) - 1.0) / (w * w)),
          0.5 * a_peak * (t - std::sin(w * t) / w), 0.5 * a_peak * (1.0 - std::cos(w * t))};
}

SmoothSpeedProfile::Sample SmoothSpeedProfile::sample(double t_s) const {
  if (length_m_ == 0.0 || t_s <= 0.0) return {0.0, 0.0, 0.0};
  const double total = duration_s();
  if (t_s >= total) return {length_m_, 0.0, 0.0};
  if (t_s < ramp_s_) return ramp(t_s);
  if (t_s <= ramp_s_ + cruise_s_) {
    const double ramp_distance = 0.5 * peak_speed_mps_ * ramp_s_;
    return {ramp_distance + peak_speed_mps_ * (t_s - ramp_s_), peak_speed_mps_, 0.0};
  }
  // Deceleration mirrors the acceleration pulse in time.
  const Sample m = ramp(total - t_s);
  return {length_m_ - m.s_m, m.v_mps, -m.a_mps2};
}

}  // namespace uavsim::planning
