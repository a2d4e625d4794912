#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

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

// The metrics of one flight, accumulated as it goes: tracking and yaw errors at every control
// step, jerk from the logged velocities, energy at every physics step, and (land missions) the
// errors of the last kFinalWindow_s before touchdown.
class FlightMetrics {
 public:
  static constexpr double kFinalWindow_s = 2.0;  // of final_horizontal/vertical_rmse_m

  // log_dt_s: the period of the logged velocities; final_window: keep the last errors.
  FlightMetrics(double log_dt_s, bool final_window) : jerk_(log_dt_s), final_(final_window) {}

  // At a control step at t: the tracking error e_W (true minus reference position) and the
  // yaw error (wrapped).
  void addControlStep(double t_s, const Eigen::Vector3d& e_W, double e_yaw_rad);
  void addLoggedVelocity(const Eigen::Vector3d& v_W) { jerk_.addVelocity(v_W); }
  void addEnergy(double power_W, double dt_s) { energy_J_ += power_W * dt_s; }

  // RMSE of the horizontal and vertical errors over the final window; none when empty.
  std::optional<std::pair<double, double>> finalRmse_m() const;

  const ErrorStats& tracking() const { return tracking_; }
  const ErrorStats& yaw() const { return yaw_; }
  const JerkEstimator& jerk() const { return jerk_; }
  double energy_J() const { return energy_J_; }

 private:
  ErrorStats tracking_;
  ErrorStats yaw_;
  JerkEstimator jerk_;
  double energy_J_ = 0.0;
  bool final_;
  // (time, horizontal error^2, vertical error^2) of the control steps in the final window.
  std::deque<Eigen::Vector3d> final_errors_;
};

}  // namespace uavsim::sim
