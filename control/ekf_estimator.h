#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>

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
// correctPosition() handles latency with the usual delayed-measurement approximation: the
// fix is compared with the nominal position at t_measured_s, interpolated in a buffer of the
// last second of nominal positions, and the correction is applied to the current state with
// the current covariance (the error is taken to be unchanged over the latency). Each
// correction also shifts the buffered positions, so the next fix does not count it again.
//
// Variances (initial, per-step process noise, measurement) are floored at 1e-12 in their
// units, so zero sigmas never make the innovation covariance singular. P is updated in
// Joseph form and kept symmetric; the error is reset into the nominal state after every
// correction. Non-finite or invalid inputs are ignored and counted (rejectedInputs()), and a
// step that would make the state non-finite is undone: the estimate always stays finite.
class EkfEstimator {
 public:
  static constexpr int kStates = 15;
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
  // t_measured_s <= time_s() (a newer time uses the newest buffered position). Returns
  // false, changing nothing, for non-finite input, a negative sigma, or a fix older than
  // the buffer (about 1 s).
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

  Nominal nominal() const { return {p_W_, v_W_, q_WB_, b_g_B_, b_a_B_}; }
  void restore(const Nominal& n);
  bool finite() const;
  void recordPosition();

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
  int rejected_inputs_ = 0;
};

}  // namespace uavsim::control
