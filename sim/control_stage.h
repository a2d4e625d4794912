#pragma once

#include <cstdint>

#include "control/cascade_controller.h"
#include "control/reference_point.h"
#include "control/vehicle_config.h"
#include "sim/flight_data.h"
#include "sim/flight_metrics.h"
#include "sim/physics/vehicle_params.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// What the controller is told of the vehicle. The controller's model is its own: a study of
// model mismatch would give it values other than the true vehicle's.
control::VehicleConfig controlConfig(const VehicleParams& vehicle);

// Stage "control": the cascaded controller at control_hz, with a zero-order hold between
// its steps. Reads d.estimate and the target; writes d.thrust_cmd_N.
class ControlStage {
 public:
  explicit ControlStage(const Scenario& scenario);

  bool due(std::int64_t n) const { return n % every_ == 0; }
  double dt_s() const { return dt_s_; }

  // One controller update towards `target`; false when the controller refused its input (a
  // non-finite state or reference), and d.thrust_cmd_N is then left as it was.
  bool update(FlightData& d, const control::ReferencePoint& target);
  // The same through the rate loop and mixer alone, for a caller's collective thrust (N) and
  // body rates (rad/s).
  bool updateRates(FlightData& d, double collective_N, const Eigen::Vector3d& omega_B_radps);

  // Wall time of one controller update, microseconds.
  const ErrorStats& stepTime_us() const { return step_time_us_; }

 private:
  int every_;  // physics steps per control step
  double dt_s_;
  control::CascadeController controller_;
  ErrorStats step_time_us_;
};

}  // namespace uavsim::sim
