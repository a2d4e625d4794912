#pragma once

#include <vector>

#include "control/reactive_avoidance.h"
#include "control/reference_point.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/obstacle_sensor.h"

namespace uavsim::sim {

// Stage "react": the obstacle sensor tracks the dynamic obstacles from the estimate, and the
// reactive layer moves the reference off the global path away from predicted encounters.
// Enabled with controller.reactive when the flight has dynamic obstacles. The layer sees the
// static world through its own clearance monitor (whose minima nobody reads).
class ReactiveStage {
 public:
  ReactiveStage(const Scenario& scenario, const ClearanceMonitor::Geometry& geometry,
                bool has_dynamic_obstacles);
  ReactiveStage(const ReactiveStage&) = delete;  // the layer holds a probe into this object
  ReactiveStage& operator=(const ReactiveStage&) = delete;

  bool enabled() const { return enabled_; }

  // Every physics step: reads d.t_s, d.x.p_W, d.estimate.p_W and the obstacles' true
  // positions (d.obstacle_poses_W); updates the tracks.
  void sense(const FlightModel& model, const FlightData& d);

  // At a control step: reads d.estimate; returns `global` moved aside, or `global` itself
  // when the stage is off.
  control::ReferencePoint adjust(const control::ReferencePoint& global, const FlightData& d,
                                 double dt_s);

 private:
  control::ReactiveParams layerParams(const Scenario& scenario);

  bool enabled_;
  ObstacleSensor sensor_;
  std::vector<TrackedTruth> truths_;  // what the sensor sees of d.obstacle_poses_W
  ClearanceMonitor probe_;
  control::ReactiveAvoidance avoidance_;
};

}  // namespace uavsim::sim
