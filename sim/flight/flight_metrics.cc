#include "sim/flight/flight_metrics.h"

#include <cmath>

namespace uavsim::sim {

double ErrorStats::mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }

double ErrorStats::rms() const {
  return count_ ? std::sqrt(sum_sq_ / static_cast<double>(count_)) : 0.0;
}

void JerkEstimator::addVelocity(const Eigen::Vector3d& v_W) {
  if (samples_ >= 2) stats_.add(((v_W - 2.0 * v_prev1_ + v_prev2_) / (h_s_ * h_s_)).norm());
  v_prev2_ = v_prev1_;
  v_prev1_ = v_W;
  ++samples_;
}

void FlightMetrics::addControlStep(double t_s, const Eigen::Vector3d& e_W, double e_yaw_rad) {
  tracking_.add(e_W.norm());
  if (final_) {
    final_errors_.emplace_back(t_s, e_W.head<2>().squaredNorm(), e_W.z() * e_W.z());
    while (final_errors_.front().x() < t_s - kFinalWindow_s - 1e-9) final_errors_.pop_front();
  }
  yaw_.add(std::abs(e_yaw_rad));
}

std::optional<std::pair<double, double>> FlightMetrics::finalRmse_m() const {
  if (final_errors_.empty()) return std::nullopt;
  double h2 = 0.0, v2 = 0.0;
  for (const Eigen::Vector3d& e : final_errors_) h2 += e.y(), v2 += e.z();
  const double count = static_cast<double>(final_errors_.size());
  return std::make_pair(std::sqrt(h2 / count), std::sqrt(v2 / count));
}

}  // namespace uavsim::sim
