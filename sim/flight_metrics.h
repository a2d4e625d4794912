#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace uavsim::sim {

// Running mean, RMS and maximum of a non-negative error signal.
class ErrorStats {
 public:
  void add(double error) {
    sum_ += error;
    sum_sq_ += error * error;
    if (error > max_) max_ = error;
    ++count_;
  }
  std::size_t count() const { return count_; }
  double mean() const;
  double rms() const;
  double max() const { return max_; }

 private:
  double sum_ = 0.0;
  double sum_sq_ = 0.0;
  double max_ = 0.0;
  std::size_t count_ = 0;
};

// Jerk of the true motion from velocity samples taken every h seconds:
// j_k = (v_{k+1} - 2 v_k + v_{k-1}) / h^2, the central second difference of velocity.
// Differencing at h (10 ms at the default log rate) rather than at the physics step is
// the filter: it is blind above 1/(2h) Hz, where only step-to-step integration noise
// lives, and passes the motion the controller and motors produce.
class JerkEstimator {
 public:
  explicit JerkEstimator(double h_s) : h_s_(h_s) {}
  void addVelocity(const Eigen::Vector3d& v_W);
  std::size_t count() const { return stats_.count(); }
  double mean_mps3() const { return stats_.mean(); }
  double max_mps3() const { return stats_.max(); }

 private:
  double h_s_;
  Eigen::Vector3d v_prev2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_prev1_ = Eigen::Vector3d::Zero();
  std::size_t samples_ = 0;
  ErrorStats stats_;
};

}  // namespace uavsim::sim
