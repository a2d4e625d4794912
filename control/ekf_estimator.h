#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <vector>

#include "control/gravity.h"
#include "control/vehicle_state.h"

namespace uavsim::control {

// Noise model and initial uncertainty of EkfEstimator. The IMU terms mean what they mean
// for the simulated IMU (sim/imu_sensor.h): gyro_noise_radps and accel_noise_mps2 are the
// standard deviations of one sample at the rate predict() is called, the walks are random
// walk intensities (rad/s/sqrt(s), m/s^2/sqrt(s)). Every value must be finite and >= 0.
struct EkfParams {
  double gyro_noise_radps = 0.0;
  double accel_noise_mps2 = 0.0;
  double gyro_bias_walk = 0.0;
  double accel_bias_walk = 0.0;
  double gravity_mps2 = kStandardGravity_mps2;  // > 0
  double initial_position_sigma_m = 0.1;
  double initial_velocity_sigma_mps = 0.1;
  double initial_attitude_sigma_rad = 0.02;
  double initial_gyro_bias_sigma_radps = 0.01;
  double initial_accel_bias_sigma_mps2 = 0.1;
  // The largest latency of the fixes it is given, in [0, kMaxLatency_s]: the filter keeps its
  // steps of that long (and a little more) to fuse a late fix at the time it was taken.
  double max_latency_s = 1.0;
};

// Error-state (multiplicative) extended Kalman filter for IMU dead reckoning corrected by
// position fixes (Sola, "Quaternion kinematics for the error-state Kalman filter", 2017).
//
// Nominal state: p_W, v_W, q_WB, gyro bias b_g (rad/s), accel bias b_a (m/s^2), the biases
// in the body frame. Error state, 15 entries in this order:
//   dp_W, dv_W, dtheta_B, db_g, db_a,  with q_WB,true = q_WB (x) Exp(dtheta_B),
// the attitude error a small rotation in the body frame (so it does not depend on yaw).
//
// predict() takes one IMU sample, omega_meas = omega + b_g + n_g, f_meas = R^T (a - g) +
// b_a + n_a (world ENU, g = (0, 0, -gravity)), taken at the end of the dt_s it covers. The
// interval is integrated with the mean of this sample and the previous one (trapezoid rule):
// the samples are instantaneous, and using the end sample alone would lag by dt_s / 2.
// Process noise: the white-noise density of a per-sample sigma is sigma * sqrt(dt_s), so one
// step adds sigma^2 dt_s^2 to the velocity (accel) and attitude (gyro) variances, and
// walk^2 dt_s to the bias variances.
//
// correctPosition() fuses a late fix where it belongs: the filter keeps its state and
// covariance after each IMU step of the last max_latency_s, with the step's sample; a fix
// measured at t_measured_s is fused at the first kept step at or after it (against the nominal
// position interpolated at t_measured_s between that step and the one before), and the
// filter steps again from there through the kept samples to the present, fusing again the
// fixes already fused on the way. So a fix of any latency the buffer holds updates the state
// and covariance it measured, as a fix without latency would (the usual approximation, the
// present state corrected with the present covariance, diverged at 0.3 s latency with exact
// fixes). With max_latency_s = 0 nothing is kept and that approximation is used, over a
// buffer of the last second's nominal positions (right for a latency of an IMU step).
//
// Variances (initial, per-step process noise, measurement) are floored at 1e-12 in their
// units, so zero sigmas never make the innovation covariance singular. P is updated in
// Joseph form and kept symmetric; the error is reset into the nominal state after every
// correction. Non-finite or invalid inputs are ignored and counted (rejectedInputs()), and a
// step that would make the state non-finite is undone: the estimate always stays finite.
class EkfEstimator {
 public:
  static constexpr int kStates = 15;
  // The longest latency a fix may have (EkfParams::max_latency_s).
  static constexpr double kMaxLatency_s = 1.0;
  // First index of each error-state block.
  static constexpr int kPosition = 0, kVelocity = 3, kAttitude = 6, kGyroBias = 9, kAccelBias = 12;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;

  // Starts at `initial` (biases 0) at time t0_s. Throws std::invalid_argument for a
  // parameter that is negative or not finite, or a non-finite initial state.
  EkfEstimator(const EkfParams& params, const VehicleState& initial, double t0_s = 0.0);

  // Propagates by one IMU sample over dt_s > 0 and advances time_s() by dt_s. A non-finite
  // sample is replaced by the last good one (time still advances); a dt_s that is not
  // finite and > 0 is ignored.
  void predict(const Eigen::Vector3d& omega_meas_B, const Eigen::Vector3d& f_meas_B, double dt_s);

  // Fuses a position fix p_meas_W (per-axis standard deviation sigma_m) measured at
  // t_measured_s <= time_s() (a newer time counts as the present). Returns false, changing
  // nothing, for non-finite input, a negative sigma, or a fix older than the steps kept
  // (max_latency_s).
  bool correctPosition(const Eigen::Vector3d& p_meas_W, double sigma_m, double t_measured_s);

  // The nominal state; omega_B and f_B are the last gyro and accelerometer samples minus the
  // estimated biases.
  VehicleState estimate() const;
  const Covariance& covariance() const { return P_; }
  double time_s() const { return time_s_; }
  const Eigen::Vector3d& gyroBias_B() const { return b_g_B_; }
  const Eigen::Vector3d& accelBias_B() const { return b_a_B_; }
  // Inputs ignored so far (non-finite, invalid dt or sigma, too old, or a step undone).
  int rejectedInputs() const { return rejected_inputs_; }

 private:
  struct PastPosition {
    double t_s;
    Eigen::Vector3d p_W;
  };
  struct Nominal {
    Eigen::Vector3d p_W, v_W;
    Eigen::Quaterniond q_WB;
    Eigen::Vector3d b_g_B, b_a_B;
  };

  // The filter after a kept IMU step, before the fixes fused at it; the step's sample; those
  // fixes (each with where its measurement time lies between the step before and this one).
  struct Fix {
    Eigen::Vector3d p_meas_W;
    double sigma_m, fraction;
  };
  struct Step {
    double t_s;
    Nominal x;
    Covariance P;
    Eigen::Vector3d gyro_in_B, accel_in_B;  // predict()'s arguments
    double dt_s;
    Eigen::Vector3d last_gyro_B, last_accel_B;
    bool has_sample;
    std::vector<Fix> fixes;
    Eigen::Vector3d p_fused_W;  // the nominal position once they are fused
  };

  Nominal nominal() const { return {p_W_, v_W_, q_WB_, b_g_B_, b_a_B_}; }
  void restore(const Nominal& n);
  bool finite() const;
  void recordPosition();
  // predict()'s propagation, and correctPosition()'s update against the nominal position
  // p_then_W (its correction of the position in *dp_W); false when it was undone.
  void propagate(const Eigen::Vector3d& omega_meas_B, const Eigen::Vector3d& f_meas_B, double dt_s);
  bool update(const Eigen::Vector3d& p_meas_W, double sigma_m, const Eigen::Vector3d& p_then_W,
              Eigen::Vector3d* dp_W);
  // Fuses the fixes of steps_[k] into the present state (which is that step's); the count of
  // those from index first_counted on that were undone.
  int fuseFixesOf(std::size_t k, std::size_t first_counted);
  void keepStep(const Eigen::Vector3d& gyro_in_B, const Eigen::Vector3d& accel_in_B, double dt_s);
  bool correctLate(const Eigen::Vector3d& p_meas_W, double sigma_m, double t_measured_s);

  EkfParams params_;
  Eigen::Vector3d p_W_, v_W_;
  Eigen::Quaterniond q_WB_;
  Eigen::Vector3d b_g_B_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_a_B_ = Eigen::Vector3d::Zero();
  Covariance P_ = Covariance::Zero();
  double time_s_;
  Eigen::Vector3d last_gyro_B_;  // the last good samples, as measured
  Eigen::Vector3d last_accel_B_;
  bool has_sample_ = false;           // whether last_gyro_B_, last_accel_B_ were measured
  std::deque<PastPosition> history_;  // oldest first, spans about 1 s
  std::deque<Step> steps_;            // oldest first, spans max_latency_s and a margin
  int rejected_inputs_ = 0;
};

}  // namespace uavsim::control
