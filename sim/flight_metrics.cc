#include "sim/flight_metrics.h"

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

}  // namespace uavsim::sim
