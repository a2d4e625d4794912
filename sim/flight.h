#pragma once

#include "planning/trajectory.h"
#include "sim/flight_result.h"
#include "sim/scenario.h"

namespace uavsim::sim {

// One simulated flight: plan, build the reference, then step physics at physics_hz,
// control at control_hz, clearance at clearance_hz and the log at log_hz until the
// vehicle has settled at the goal, collided, diverged or run out of time. A pure
// function of the scenario (which holds the seed).
// Throws LoadError when the scenario asks for something this build does not simulate.
FlightResult fly(const Scenario& scenario);

// The flight alone, along a given reference (for tests and planners of the caller's
// own): `plan` is reported as is. Success is judged at scenario.mission.goal_W.
FlightResult flyReference(const Scenario& scenario, const planning::Trajectory& reference,
                          PlanningSummary plan);

}  // namespace uavsim::sim
