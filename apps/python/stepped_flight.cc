#include "apps/python/stepped_flight.h"

#include <utility>

namespace uavsim::python {
namespace {

const sim::MissionPlan& found(const sim::Scenario& s, const sim::MissionPlan& plan) {
  if (!plan.found()) throw NoPathError(sim::noPathDetail(s, plan));
  return plan;
}

}  // namespace

SteppedFlight::SteppedFlight(sim::Scenario scenario, std::shared_ptr<const sim::WorldModel> world)
    : scenario_(std::move(scenario)),
      world_(world ? std::move(world) : std::make_shared<const sim::WorldModel>(scenario_.world)),
      plan_(sim::planMission(scenario_, *world_)),
      flight_(scenario_, found(scenario_, plan_).trajectory(), sim::planningSummary(plan_),
              world_) {}

void SteppedFlight::step(const sim::ExternalCommand& command) {
  flight_.command(command);
  // Counted rather than to controlStepNext(): after a touchdown there are no control steps,
  // and a step is still one control period.
  const int every = scenario_.sim.physics_hz / scenario_.sim.control_hz;
  do {
    if (!flight_.step()) return;
  } while (flight_.data().n % every != 0);
}

const sim::FlightResult& SteppedFlight::finalResult() const {
  if (!final_) final_ = flight_.result();
  return *final_;
}

sim::FlightResult SteppedFlight::result() const { return final_ ? *final_ : flight_.result(); }

}  // namespace uavsim::python
