#include "control/mixer.h"

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace uavsim::control {
namespace {

// Largest s in [0, 1] with lo <= base + s * delta <= hi, for a base that fits.
double largestFittingFraction(const Eigen::Vector4d& base, const Eigen::Vector4d& delta, double lo,
                              double hi) {
  double s = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (delta[k] > 0.0) {
      s = std::min(s, (hi - base[k]) / delta[k]);
    } else if (delta[k] < 0.0) {
      s = std::min(s, (lo - base[k]) / delta[k]);
    }
  }
  return std::max(s, 0.0);
}

}  // namespace

Mixer::Mixer(double arm_length_m, double km_over_kf_m, double min_rotor_thrust_N,
             double max_rotor_thrust_N)
    : arm_length_m_(arm_length_m),
      min_rotor_thrust_N_(min_rotor_thrust_N),
      max_rotor_thrust_N_(max_rotor_thrust_N) {
  if (!(std::isfinite(arm_length_m) && arm_length_m > 0.0)) {
    throw std::invalid_argument("mixer arm_length_m is " + std::to_string(arm_length_m) +
                                "; give the rotor distance from the centre, > 0 metres");
  }
  if (!(std::isfinite(km_over_kf_m) && km_over_kf_m > 0.0)) {
    throw std::invalid_argument("mixer km_over_kf_m is " + std::to_string(km_over_kf_m) +
                                "; give the rotor drag-torque to thrust ratio km/kf, > 0 metres");
  }
  if (!(std::isfinite(min_rotor_thrust_N) && std::isfinite(max_rotor_thrust_N) &&
        min_rotor_thrust_N >= 0.0 && min_rotor_thrust_N < max_rotor_thrust_N)) {
    throw std::invalid_argument(
        "mixer rotor thrust range is [" + std::to_string(min_rotor_thrust_N) + ", " +
        std::to_string(max_rotor_thrust_N) + "] N; it needs 0 <= min < max, both finite");
  }
  const double d = arm_length_m / std::numbers::sqrt2;
  const double c = km_over_kf_m;
  // clang-format off
  allocation_ <<  1.0, 1.0,  1.0,  1.0,
                    d,   d,   -d,   -d,
                   -d,   d,    d,   -d,
                   -c,   c,   -c,    c;
  // clang-format on
  allocation_inverse_ = allocation_.inverse();
}

Eigen::Vector3d Mixer::rotorPosition_B(int k) const {
  assert(k >= 0 && k < 4);
  const double azimuth_rad = std::numbers::pi / 4.0 + k * std::numbers::pi / 2.0;
  return {arm_length_m_ * std::cos(azimuth_rad), arm_length_m_ * std::sin(azimuth_rad), 0.0};
}

MixerOutput Mixer::mix(double collective_N, const Eigen::Vector3d& moment_B_Nm) const {
  const double lo = min_rotor_thrust_N_;
  const double hi = max_rotor_thrust_N_;
  const Eigen::Vector4d roll_pitch =
      allocation_inverse_.col(1) * moment_B_Nm.x() + allocation_inverse_.col(2) * moment_B_Nm.y();
  const Eigen::Vector4d yaw = allocation_inverse_.col(3) * moment_B_Nm.z();

  MixerOutput out;
  Eigen::Vector4d thrust = allocation_inverse_.col(0) * collective_N + roll_pitch;
  if (thrust.minCoeff() < lo || thrust.maxCoeff() > hi) {
    out.saturated = true;
    const double spread = roll_pitch.maxCoeff() - roll_pitch.minCoeff();
    if (spread <= hi - lo) {
      // Shift the collective as little as possible; the interval is not empty.
      const double shift = std::clamp(0.0, lo - thrust.minCoeff(), hi - thrust.maxCoeff());
      thrust.array() += shift;
    } else {
      out.roll_pitch_fraction = (hi - lo) / spread;
      thrust = roll_pitch * out.roll_pitch_fraction;
      thrust.array() += lo - thrust.minCoeff();
    }
  }
  out.yaw_fraction = largestFittingFraction(thrust, yaw, lo, hi);
  if (out.yaw_fraction < 1.0) out.saturated = true;
  thrust += out.yaw_fraction * yaw;
  // Only rounding can leave the range here.
  out.rotor_thrust_N = thrust.cwiseMax(lo).cwiseMin(hi);
  const Eigen::Vector4d wrench = allocation_ * out.rotor_thrust_N;
  out.collective_N = wrench[0];
  out.moment_B_Nm = wrench.tail<3>();
  return out;
}

}  // namespace uavsim::control
