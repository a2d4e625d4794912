#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/reference_point.h"
#include "planning/map_view.h"
#include "planning/trajectory.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/range_sensor.h"
#include "sim/world/world_range.h"

namespace uavsim::sim {

// One simulated flight: plan, build the reference, then step physics at physics_hz,
// control at control_hz, clearance at clearance_hz and the log at log_hz until the
// vehicle has settled at the goal, collided, diverged or run out of time. A pure
// function of the scenario (which holds the seed).
//
// The loop, one iteration per physics step n (t = n / physics_hz), each line a stage of
// its own (sim/flight/<stage>.h says what it reads and writes of FlightData):
//
//   for n = 0 .. ceil(max_time * physics_hz):
//     moving.update(d)               moving obstacles to their poses at t (MovingObstacles),
//     moving.pose(physics)           and the physics world's bodies to them
//     estimation.update(d)           sense and estimate: IMU, GPS, EKF or the truth
//     reactive.sense(d)              the obstacle sensor's tracks, from the estimate
//     mapping.sense(d)               a range scan into the online map, at its rate (MappingStage)
//     camera.update(model, d)        the gimbal slews; a frame scored at rate_hz (CameraStage)
//     d.wind = wind.advance(t, p)    mean, shear, turbulence, gusts at the vehicle
//     clearance.sample(d)            exact clearance at clearance_hz (ClearanceStage)
//     log.sample(d)                  a trajectory.csv row at log_hz (FlightLog)
//     stop if settled, at max_time, or landed and at rest
//     landing.advance(t)             the final descent begins (LandingPhase)
//     if landed: motors off
//     else if a control step:
//       replanning.update(d)         at rate_hz: the reference against the map (ReplanningStage)
//       d.ref = reference(t)         the planned (or re-planned) reference, and the descent
//       target = reactive.adjust()   moved aside from predicted encounters
//       control.update(d, target)    the cascade: position, attitude, rate, mixer
//       metrics.addControlStep()     tracking and yaw errors (FlightMetrics)
//     battery.limit(d)               top rotor speed from the voltage (BatteryStage)
//     actuation.update(d)            motors, ground effect
//     physics.step()                 Bullet, exactly one step of 1 / physics_hz: d.x, d.contacts
//     battery.draw(d)                the step's electrical energy from the pack
//     stop if diverged               the state is not a flight any more
//     stop if the battery cut off    failure "battery"
//     verdict: touchdown (landing) or collision (ClearanceStage::collisions)
//     settle: at the goal within tolerance for settle_time after the reference ends
//
// Adding a stage is adding its object and its line here; the others do not change.
FlightResult fly(const Scenario& scenario);
// The same flight, bit for bit, in the given model of the scenario's world (`world`: built when
// null; a batch's runs that fly in one world share one).
FlightResult fly(const Scenario& scenario, std::shared_ptr<const WorldModel> world);
// The same flight, calling `poll` with the flight's time (s) every 4096 physics steps
// (milliseconds of wall time): what it throws ends the flight and propagates (the Python module
// checks for Ctrl-C there, the command line tells a long flight's progress).
FlightResult fly(const Scenario& scenario, std::shared_ptr<const WorldModel> world,
                 const std::function<void(double)>& poll);

struct MissionPlan;
// The planning block of a flight's result, from the plan it flies.
PlanningSummary planningSummary(const MissionPlan& plan);
// Why a plan that found no path is not flown: the failure_detail of fly()'s no_path result.
std::string noPathDetail(const Scenario& scenario, const MissionPlan& plan);

// The flight alone, along a given reference (for tests and planners of the caller's
// own): `plan` is reported as is. Success is judged at scenario.mission.goal_W. It steps a
// Flight (below) to its end.
FlightResult flyReference(const Scenario& scenario, const planning::Trajectory& reference,
                          PlanningSummary plan);
FlightResult flyReference(const Scenario& scenario, const planning::Trajectory& reference,
                          PlanningSummary plan, std::shared_ptr<const WorldModel> world);

// What a controller of the caller's commands at the control steps, in place of the built-in
// reference and cascade (the Python module's Env actions). It holds until replaced.
struct ExternalCommand {
  enum class Kind {
    kNone,         // the planned reference, the reactive layer and the cascade (uavsim run)
    kPosition,     // the cascade tracks `target` instead of the reference
    kRates,        // collective thrust and body rates, through the cascade's rate loop and mixer
    kRotorThrusts  // each rotor's thrust command, straight to the motors
  };
  Kind kind = Kind::kNone;
  control::ReferencePoint target;                            // kPosition
  double collective_N = 0.0;                                 // kRates
  Eigen::Vector3d omega_B_radps = Eigen::Vector3d::Zero();   // kRates
  Eigen::Vector4d rotor_thrust_N = Eigen::Vector4d::Zero();  // kRotorThrusts
};

// One flight, a physics step at a time: the loop above as an object. flyReference() is
//   Flight flight(scenario, reference, plan, world); while (flight.step()) {}
//   return flight.result();
// `scenario` and `reference` must outlive the Flight.
class Flight {
 public:
  // Throws LoadError for a land mission whose pad the world lacks.
  Flight(const Scenario& scenario, const planning::Trajectory& reference, PlanningSummary plan,
         std::shared_ptr<const WorldModel> world = nullptr);
  ~Flight();
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  // One physics step; false once the flight has ended (then it does nothing).
  bool step();
  bool ended() const;
  // The time of data().x: n / physics_hz after n steps (data().t_s is the time the last step
  // started from).
  double time_s() const;
  // Whether the next step() runs the controller (the control steps, every physics_hz /
  // control_hz steps).
  bool controlStepNext() const;
  // A command other than kNone also lets a land mission touch down at any time: its descent
  // phase begins at once (the caller's controller, not the reference, decides when to land).
  void command(const ExternalCommand& command);
  // The map re-planning watches (replanning.enabled), instead of the flight's own; call before
  // the first step(). It must outlive the Flight and cover the mission's planning grid.
  void replanOn(const planning::MapView& map);

  // The state the stages share: the true state, the estimate, the reference, wind, clearance.
  const FlightData& data() const;
  const planning::Trajectory& track() const;  // the reference, and a landing's descent
  // The online map (disturbances.sensors.range); null without a range sensor.
  const planning::MapView* map() const;
  // The returns of the range sensor's latest scan, in beam order (RangeSensor::beams_S());
  // null without a range sensor, empty before the first scan.
  const std::vector<RangeReturn>* rangeScan() const;
  // The result: final once ended(), the flight so far before. Its wall time runs from the
  // first step() to the end (with a caller stepping, the caller's time in between counts).
  FlightResult result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavsim::sim
