#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "control/vehicle_state.h"
#include "planning/trajectory.h"
#include "sim/physics/rigid_state.h"

namespace uavsim::sim {

// The mutable state of one flight that its stages hand to each other (MuJoCo's mjData to
// the scenario's mjModel). Each stage's header says which fields it reads and writes; a
// stage's own state (filters, sensors, accumulators) stays in the stage.
struct FlightData {
  std::int64_t n = 0;                                // physics step
  double t_s = 0.0;                                  // n / physics_hz
  RigidState x;                                      // the true state at t_s
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();     // true acceleration over the last step
  control::VehicleState estimate;                    // what the controller is given at t_s
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  // the air's velocity at the vehicle
  std::optional<double> clearance_m;  // the last clearance sample; none: nothing to be near
  planning::TrajectorySample ref;     // the reference at the last control step
  Eigen::Vector4d thrust_cmd_N = Eigen::Vector4d::Zero();  // held between control steps
};

}  // namespace uavsim::sim
