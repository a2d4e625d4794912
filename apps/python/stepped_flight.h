#pragma once

#include <memory>
#include <optional>
#include <stdexcept>

#include "sim/flight/flight.h"
#include "sim/mission/mission_planner.h"
#include "sim/scenario/scenario.h"

namespace uavsim::python {

// The planner found no path for an episode's scenario (Python: ValueError).
class NoPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One flight stepped from outside a control period at a time (the module's Env and the
// gymnasium environments): the scenario's mission planned, its Flight built at t = 0. No
// Python in here: the vector environment steps several on threads without the GIL.
class SteppedFlight {
 public:
  // Throws NoPathError when the planner finds no path, LoadError as the Flight does. `world`:
  // the model of scenario's world (built when null); the plan and the flight share it.
  explicit SteppedFlight(sim::Scenario scenario,
                         std::shared_ptr<const sim::WorldModel> world = nullptr);
  SteppedFlight(const SteppedFlight&) = delete;
  SteppedFlight& operator=(const SteppedFlight&) = delete;

  // `command` held for one control period: the physics steps to the next control step, or to
  // the end of the flight. Does nothing once ended.
  void step(const sim::ExternalCommand& command);

  bool ended() const { return flight_.ended(); }
  double time_s() const { return flight_.time_s(); }
  const sim::Scenario& scenario() const { return scenario_; }
  const sim::MissionPlan& plan() const { return plan_; }
  const sim::Flight& flight() const { return flight_; }
  const sim::FlightData& data() const { return flight_.data(); }

  // The result once ended, built once (a flight's result copies its whole log); before the
  // end, the flight so far (built on every call).
  const sim::FlightResult& finalResult() const;
  sim::FlightResult result() const;

 private:
  sim::Scenario scenario_;
  std::shared_ptr<const sim::WorldModel> world_;
  sim::MissionPlan plan_;
  sim::Flight flight_;                              // refers to scenario_ and plan_'s reference
  mutable std::optional<sim::FlightResult> final_;  // one thread steps a flight at a time
};

}  // namespace uavsim::python
