#include "sim/sensors/obstacle_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::sim {
namespace {

// Step times are sums of dt: without a tolerance, t = 0.05 might miss the sample due then.
constexpr double kTimeTolerance_s = 1e-9;

}  // namespace

void ObstacleSensorParams::validate() const {
  requirePositive(range_m, "obstacle sensor", "range_m");
  requireNonNegative(sigma_m, "obstacle sensor", "sigma_m");
  requirePositive(rate_hz, "obstacle sensor", "rate_hz");
}

ObstacleSensor::ObstacleSensor(const ObstacleSensorParams& params, std::uint64_t seed)
    : params_(params), normal_(seed) {
  params_.validate();
}

bool ObstacleSensor::update(double t_s, const Eigen::Vector3d& p_true_W,
                            const Eigen::Vector3d& p_est_W,
                            const std::vector<TrackedTruth>& obstacles) {
  if (filters_.size() != obstacles.size()) filters_.resize(obstacles.size());
  const double rate = params_.rate_hz;
  const bool measuring = t_s + kTimeTolerance_s >= static_cast<double>(next_k_) / rate;
  if (measuring) {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      Eigen::Vector3d noise_W;
      for (int k = 0; k < 3; ++k) noise_W[k] = params_.sigma_m * normal_.next();
      Track& track = filters_[i];
      const Eigen::Vector3d relative_W = obstacles[i].p_W - p_true_W;
      if (relative_W.norm() > params_.range_m) {
        track.live = false;
        continue;
      }
      const Eigen::Vector3d z_W = p_est_W + relative_W + noise_W;
      const double dt_s = t_s - track.t_s;
      if (!track.live || !(dt_s > 0.0)) {
        track = {true, t_s, z_W, Eigen::Vector3d::Zero()};
        continue;
      }
      const Eigen::Vector3d predicted_W = track.p_W + track.v_W * dt_s;
      const Eigen::Vector3d residual_W = z_W - predicted_W;
      track.p_W = predicted_W + kAlpha * residual_W;
      track.v_W += (kBeta / dt_s) * residual_W;
      track.t_s = t_s;
    }
    const double k_after = std::floor((t_s + kTimeTolerance_s) * rate) + 1.0;
    next_k_ = std::max(next_k_ + 1, static_cast<std::uint64_t>(std::max(k_after, 0.0)));
  }
  tracks_.clear();
  for (std::size_t i = 0; i < filters_.size(); ++i) {
    const Track& track = filters_[i];
    if (!track.live) continue;
    tracks_.push_back({static_cast<int>(i), track.p_W + track.v_W * (t_s - track.t_s), track.v_W,
                       obstacles[i].bounding_radius_m});
  }
  return measuring;
}

}  // namespace uavsim::sim
