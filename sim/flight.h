#pragma once

#include "planning/trajectory.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/flight_result.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// What the runs of a batch share: built once, read by many flights at once (also from
// several threads). Each pointer is optional (null: the flight builds its own) and must
// describe the scenario's world exactly, or the flight is wrong.
struct SharedFlightData {
  // The clearance geometry of the scenario's world (its FCL BVHs).
  const ClearanceMonitor::Geometry* clearance = nullptr;
};

// One simulated flight: plan, build the reference, then step physics at physics_hz,
// control at control_hz, clearance at clearance_hz and the log at log_hz until the
// vehicle has settled at the goal, collided, diverged or run out of time. A pure
// function of the scenario (which holds the seed).
//
// The loop, one iteration per physics step n (t = n / physics_hz), each line a stage of
// its own (sim/<stage>.h says what it reads and writes of FlightData):
//
//   for n = 0 .. ceil(max_time * physics_hz):
//     obstacles.moveTo(t)            moving obstacles to their poses at t (MovingObstacles)
//     estimation.update(d)           sense and estimate: IMU, GPS, EKF or the truth
//     reactive.sense(d)              the obstacle sensor's tracks, from the estimate
//     d.wind = wind.advance(t, p)    mean, shear, turbulence, gusts at the vehicle
//     clearance.sample(d)            exact clearance at clearance_hz (ClearanceStage)
//     log.sample(d)                  a trajectory.csv row at log_hz (FlightLog)
//     stop if settled, at max_time, or landed and at rest
//     landing.advance(t)             the final descent begins (LandingPhase)
//     if landed: motors off
//     else if a control step:
//       d.ref = reference(t)         the planned reference (and the descent)
//       target = reactive.adjust()   moved aside from predicted encounters
//       control.update(d, target)    the cascade: position, attitude, rate, mixer
//       metrics.addControlStep()     tracking and yaw errors (FlightMetrics)
//     battery.limit(actuation)       top rotor speed from the voltage (BatteryStage)
//     actuation.update(d)            motors, ground effect
//     physics.step()                 Bullet, exactly one step of 1 / physics_hz
//     battery.draw(motors)           the step's electrical energy from the pack
//     stop if diverged               the state is not a flight any more
//     stop if the battery cut off    failure "battery"
//     verdict: touchdown (landing) or collision (ClearanceStage::collisions)
//     settle: at the goal within tolerance for settle_time after the reference ends
//
// Adding a stage is adding its object and its line here; the others do not change.
FlightResult fly(const Scenario& scenario);
// The same flight, bit for bit, using what `shared` holds instead of building it.
FlightResult fly(const Scenario& scenario, const SharedFlightData& shared);

// The flight alone, along a given reference (for tests and planners of the caller's
// own): `plan` is reported as is. Success is judged at scenario.mission.goal_W.
FlightResult flyReference(const Scenario& scenario, const planning::Trajectory& reference,
                          PlanningSummary plan);
FlightResult flyReference(const Scenario& scenario, const planning::Trajectory& reference,
                          PlanningSummary plan, const SharedFlightData& shared);

}  // namespace uavsim::sim
