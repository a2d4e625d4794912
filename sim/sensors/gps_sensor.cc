#include "sim/sensors/gps_sensor.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace uavsim::sim {
namespace {

// Step times are sums of dt: without a tolerance, t = 0.1 might miss the fix due at 0.1.
constexpr double kTimeTolerance_s = 1e-9;

void requireNonNegative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("GPS ") + name + " is " + std::to_string(value) +
                                "; it must be finite and >= 0");
  }
}

}  // namespace

GpsSensor::GpsSensor(const GpsParams& params, std::uint64_t seed) : params_(params), normal_(seed) {
  if (!std::isfinite(params.rate_hz) || params.rate_hz <= 0.0) {
    throw std::invalid_argument("GPS rate_hz is " + std::to_string(params.rate_hz) +
                                "; it must be finite and > 0");
  }
  requireNonNegative(params.sigma_m, "sigma_m");
  requireNonNegative(params.latency_s, "latency_s");
  requireNonNegative(params.bias_walk_m_per_sqrt_s, "bias_walk_m_per_sqrt_s");
}

std::optional<GpsFix> GpsSensor::update(double t_s, const Eigen::Vector3d& p_true_W) {
  const double rate = params_.rate_hz;
  if (t_s + kTimeTolerance_s >= static_cast<double>(next_k_) / rate) {
    const double dt_s = last_measured_s_ ? std::max(t_s - *last_measured_s_, 0.0) : 0.0;
    const double walk = params_.bias_walk_m_per_sqrt_s * std::sqrt(dt_s);
    for (int i = 0; i < 3; ++i) bias_W_[i] += walk * normal_.next();
    Eigen::Vector3d noise_W;
    for (int i = 0; i < 3; ++i) noise_W[i] = params_.sigma_m * normal_.next();
    in_flight_.push_back({t_s, p_true_W + bias_W_ + noise_W});
    last_measured_s_ = t_s;
    // The next fix time after this step; skipped ones are not measured late.
    const double k_after = std::floor((t_s + kTimeTolerance_s) * rate) + 1.0;
    next_k_ = std::max(next_k_ + 1, static_cast<std::uint64_t>(std::max(k_after, 0.0)));
  }
  std::optional<GpsFix> delivered;
  while (!in_flight_.empty() &&
         t_s + kTimeTolerance_s >= in_flight_.front().t_measured_s + params_.latency_s) {
    delivered = in_flight_.front();
    in_flight_.pop_front();
  }
  return delivered;
}

}  // namespace uavsim::sim
