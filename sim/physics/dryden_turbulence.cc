#include "sim/physics/dryden_turbulence.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uavsim::sim {
namespace {

constexpr double kFeet_m = 0.3048;

// One step of x1' = x2, x2' = (xi - x1 - 2 T x2) / T^2 with white noise xi of intensity
// pi (so that the output's variance is the integral of its one-sided PSD over w), and the
// output sigma sqrt(L / (pi V)) (x1 + sqrt3 T x2).
double stepSecondOrder(Eigen::Vector2d& x, double T, double dt, double noise, double output_gain) {
  const double xi_dt = std::sqrt(std::numbers::pi * dt) * noise;
  x.y() += (-(x.x() + 2.0 * T * x.y()) * dt + xi_dt) / (T * T);
  x.x() += x.y() * dt;
  return output_gain * (x.x() + std::sqrt(3.0) * T * x.y());
}

}  // namespace

DrydenTurbulence::Intensity DrydenTurbulence::lowAltitude(double w20_mps, double height_m) {
  const double h_ft = std::clamp(height_m / kFeet_m, 10.0, 1000.0);
  const double base = 0.177 + 0.000823 * h_ft;
  const double sigma_w = 0.1 * w20_mps;
  const double sigma_uv = sigma_w / std::pow(base, 0.4);
  const double length_uv_m = h_ft / std::pow(base, 1.2) * kFeet_m;
  return {{sigma_uv, sigma_uv, sigma_w}, {length_uv_m, length_uv_m, h_ft * kFeet_m}};
}

DrydenTurbulence::DrydenTurbulence(const Intensity& intensity, double mean_speed_mps, double dt_s,
                                   std::uint64_t seed)
    : intensity_(intensity), speed_mps_(std::max(mean_speed_mps, 1.0)), dt_s_(dt_s), noise_(seed) {
  if (!(dt_s > 0.0) || !(intensity.sigma_mps.array() > 0.0).all() ||
      !(intensity.length_m.array() > 0.0).all() || !intensity.sigma_mps.allFinite() ||
      !intensity.length_m.allFinite()) {
    throw std::invalid_argument("Dryden turbulence needs positive finite sigmas, lengths and dt");
  }
  u_decay_ = std::exp(-dt_s * speed_mps_ / intensity.length_m.x());
  u_kick_ = intensity.sigma_mps.x() * std::sqrt(1.0 - u_decay_ * u_decay_);
  // Start the u channel in its stationary distribution; v and w settle within seconds.
  velocity_.x() = intensity.sigma_mps.x() * noise_.next();
}

void DrydenTurbulence::setIntensity(const Intensity& intensity) {
  if (intensity.sigma_mps == intensity_.sigma_mps && intensity.length_m == intensity_.length_m) {
    return;
  }
  intensity_ = intensity;
  u_decay_ = std::exp(-dt_s_ * speed_mps_ / intensity.length_m.x());
  u_kick_ = intensity.sigma_mps.x() * std::sqrt(1.0 - u_decay_ * u_decay_);
}

const Eigen::Vector3d& DrydenTurbulence::step() {
  velocity_.x() = u_decay_ * velocity_.x() + u_kick_ * noise_.next();
  const double Tv = intensity_.length_m.y() / speed_mps_;
  const double Tw = intensity_.length_m.z() / speed_mps_;
  const double gv = intensity_.sigma_mps.y() * std::sqrt(Tv / std::numbers::pi);
  const double gw = intensity_.sigma_mps.z() * std::sqrt(Tw / std::numbers::pi);
  velocity_.y() = stepSecondOrder(v_state_, Tv, dt_s_, noise_.next(), gv);
  velocity_.z() = stepSecondOrder(w_state_, Tw, dt_s_, noise_.next(), gw);
  return velocity_;
}

double DrydenTurbulence::psd(int axis, double omega) const {
  const double sigma = intensity_.sigma_mps[axis];
  const double L = intensity_.length_m[axis];
  const double x = L * omega / speed_mps_;
  if (axis == 0) return sigma * sigma * 2.0 * L / (std::numbers::pi * speed_mps_) / (1.0 + x * x);
  return sigma * sigma * L / (std::numbers::pi * speed_mps_) * (1.0 + 3.0 * x * x) /
         ((1.0 + x * x) * (1.0 + x * x));
}

}  // namespace uavsim::sim
