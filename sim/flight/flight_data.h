#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "control/vehicle_state.h"
#include "planning/trajectory.h"
#include "sim/model/world.h"
#include "sim/physics/physics_world.h"
#include "sim/physics/rigid_state.h"

namespace uavsim::sim {

// The mutable state of one flight, which its stages hand to each other (MuJoCo's mjData to the
// FlightModel's mjModel): every stage reads and writes the flight through it, and the physics
// world is the engine that advances it. Each stage's header says which fields it reads and
// writes; a stage's private filters and accumulators, which no other stage reads, stay in it.
struct FlightData {
  std::int64_t n = 0;                                // physics step
  double t_s = 0.0;                                  // n / physics_hz
  RigidState x;                                      // the true state at t_s
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();     // true acceleration over the last step
  control::VehicleState estimate;                    // what the controller is given at t_s
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  // the air's velocity at the vehicle
  std::optional<double> clearance_m;  // the last clearance sample; none: nothing to be near
  planning::TrajectorySample ref;     // the reference at the last control step
  // What the vehicle tracks at the last control step, `ref` its sample: the plan as re-planned,
  // with a landing's descent and the route's return home (RouteStage's track). The previewing
  // controller (the MPC) and the rate feedforward read it ahead of t_s.
  const planning::Trajectory* track = nullptr;
  Eigen::Vector4d thrust_cmd_N = Eigen::Vector4d::Zero();  // held between control steps

  // The rotors after the actuation stage's step (what the physics step flies).
  Eigen::Vector4d rotor_speed_radps = Eigen::Vector4d::Zero();
  Eigen::Vector4d rotor_accel_radps2 = Eigen::Vector4d::Zero();  // over the motors' last step
  Eigen::Vector4d rotor_thrust_N = Eigen::Vector4d::Zero();
  Eigen::Vector4d rotor_thrust_factors = Eigen::Vector4d::Ones();  // the ground effect at x
  double rotor_power_W = 0.0;                                      // mechanical, against rotor drag
  // The supply: the top rotor speed's fraction of the rated one (voltage sag, <= 1), and the
  // pack's voltage under the last load and state of charge (%); none without a battery.
  double supply_factor = 1.0;
  std::optional<double> battery_V;
  std::optional<double> battery_remaining_pct;

  // The moving obstacles at t_s (or, after a step with contacts, at its end), in scenario order.
  std::vector<Eigen::Isometry3d> obstacle_poses_W;
  std::vector<double> obstacle_yaws_rad;  // the poses' headings

  // The vehicle's contacts after the last physics step (PhysicsWorld::contacts()).
  std::vector<Contact> contacts;
  // From a landing's final descent on, the pad it lands on (in the scenario's world), which
  // with the ground leaves clearance and collisions; none before.
  const LandingPad* descent_pad = nullptr;
};

}  // namespace uavsim::sim
