#pragma once

#include <optional>

#include "control/ekf_estimator.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_metrics.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/gps_sensor.h"
#include "sim/sensors/imu_sensor.h"

namespace uavsim::sim {

// Stages "sense" and "estimate": with controller.estimator ekf, the IMU and the GPS sample the
// true state and the error-state EKF fuses them; with truth, the controller is given the
// true state. Reads d.t_s, d.x, d.a_W; writes d.estimate.
class EstimationStage {
 public:
  EstimationStage(const Scenario& scenario, const RigidState& x0);

  void update(FlightData& d);

  // At a control step: the estimate's position error against the truth (ekf only).
  void recordError(const FlightData& d);
  // RMSE of the recorded errors; none unless the EKF runs.
  std::optional<double> rmse_m() const;

 private:
  bool use_ekf_;
  ImuSensor imu_;
  GpsSensor gps_;
  control::EkfEstimator ekf_;
  double gps_sigma_m_;  // of the fixes, as the filter is told
  ErrorStats error_;
};

}  // namespace uavsim::sim
