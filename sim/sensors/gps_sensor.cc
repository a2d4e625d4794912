#include "sim/sensors/gps_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::sim {
namespace {

// Step times are sums of dt: without a tolerance, t = 0.1 might miss the fix due at 0.1.
constexpr double kTimeTolerance_s = 1e-9;

}  // namespace

void GpsParams::validate() const {
  constexpr const char* kOwner = "GPS";
  requirePositive(rate_hz, kOwner, "rate_hz");
  requireNonNegative(sigma_m, kOwner, "sigma_m");
  requireInRange(latency_s, 0.0, kMaxLatency_s, kOwner, "latency_s");
  requireNonNegative(bias_walk_m_per_sqrt_s, kOwner, "bias_walk_m_per_sqrt_s");
  requireNonNegative(sigma_per_m, kOwner, "sigma_per_m");
  requireInRange(dropout_probability, 0.0, 1.0, kOwner, "dropout_probability", Ends::kOpenHigh);
  requireAtLeast(dropout_mean_fixes, 1.0, kOwner, "dropout_mean_fixes");
}

GpsSensor::GpsSensor(const GpsParams& params, std::uint64_t seed)
    : params_(params), normal_(seed), dropout_rng_(seed ^ 0x9e3779b97f4a7c15ULL) {
  params_.validate();
}

std::optional<GpsFix> GpsSensor::update(double t_s, const Eigen::Vector3d& p_true_W) {
  const double rate = params_.rate_hz;
  if (t_s + kTimeTolerance_s >= static_cast<double>(next_k_) / rate) {
    const double dt_s = last_measured_s_ ? std::max(t_s - *last_measured_s_, 0.0) : 0.0;
    const double walk = params_.bias_walk_m_per_sqrt_s * std::sqrt(dt_s);
    for (int i = 0; i < 3; ++i) bias_W_[i] += walk * normal_.next();
    const double sigma_m = params_.sigma_m + params_.sigma_per_m * std::max(p_true_W.z(), 0.0);
    Eigen::Vector3d noise_W;
    for (int i = 0; i < 3; ++i) noise_W[i] = sigma_m * normal_.next();
    bool lost = false;
    if (params_.dropout_probability > 0.0) {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      if (outage_left_ == 0 && u(dropout_rng_) < params_.dropout_probability) {
        // Geometric, at least one fix, mean dropout_mean_fixes.
        std::geometric_distribution<std::uint64_t> length(1.0 / params_.dropout_mean_fixes);
        outage_left_ = 1 + length(dropout_rng_);
      }
      if (outage_left_ > 0) {
        --outage_left_;
        lost = true;
      }
    }
    if (!lost) in_flight_.push_back({t_s, p_true_W + bias_W_ + noise_W, sigma_m});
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
