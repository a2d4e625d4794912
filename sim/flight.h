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
