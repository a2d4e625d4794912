#include "sim/flight/flight_model.h"

#include <cmath>
#include <utility>

namespace uavsim::sim {

FlightModel::FlightModel(const Scenario& s, std::shared_ptr<const WorldModel> world_model)
    : scenario(s),
      world(world_model ? std::move(world_model) : std::make_shared<const WorldModel>(s.world)),
      dt_s(1.0 / s.sim.physics_hz),
      max_steps(static_cast<std::int64_t>(std::ceil(s.sim.max_time_s / dt_s))),
      inflation_m(planningInflation_m(s)) {}

}  // namespace uavsim::sim
