#pragma once

#include <Eigen/Core>

namespace uavsim::control {

struct MpcParams {
  int horizon_steps = 10;
  double step_s = 0.15;                                  // a horizon of 1.5 s
  Eigen::Vector3d position_weight = {20.0, 20.0, 40.0};  // 1/m^2
  Eigen::Vector3d velocity_weight = {4.0, 4.0, 8.0};     // 1/(m/s)^2
  Eigen::Vector3d accel_weight = {0.5, 0.5, 0.5};        // 1/(m/s^2)^2
  double terminal_weight = 5.0;
  double max_horizontal_accel_mps2 = 6.0;
  double max_up_accel_mps2 = 5.0;
  double max_down_accel_mps2 = 5.0;
  double max_climb_speed_mps = 3.0;
  double max_descent_speed_mps = 2.0;
  int max_iterations = 500;  // Clp's iteration limit per solve
  // MpcController solves the QP every solve_period_s (its control step, 50 Hz) and holds the
  // first acceleration in between, while the attitude and rate loops run at every update.
  double solve_period_s = 0.02;
  // The least solve period: 10,000 solves a second bound a flight's QP cost.
  static constexpr double kMinSolvePeriod_s = 1e-4;
  // MpcController's estimate of d: the measured minus the commanded acceleration, low-passed
  // with this time constant and bounded by max_disturbance_mps2 per axis.
  double disturbance_time_constant_s = 0.5;
  double max_disturbance_mps2 = 5.0;

  // Throws InvalidValue (core/require.h) naming the field unless horizon_steps is in [1, 100],
  // step_s > 0 (any step: the model is the exact discretisation of a double integrator),
  // solve_period_s >= kMinSolvePeriod_s, the weights finite and >= 0 (accel_weight > 0) and the
  // bounds and the disturbance time constant > 0.
  void validate() const;
};

}  // namespace uavsim::control
