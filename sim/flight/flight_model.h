#pragma once

#include <cstdint>
#include <memory>

#include "sim/mission/world_model.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// A scenario compiled for flight (MuJoCo's mjModel to FlightData's mjData): what the stages read
// and none writes. The scenario stays what was read (its mission resolved); the model adds what
// is built of its world once (WorldModel: the clearance geometry, the grids, the range scene,
// shared by every run of a batch that flies in the same world) and the constants derived from it.
struct FlightModel {
  // `world`: the model of scenario.world (exactly that world, or the flight is wrong); built
  // when null. `scenario` must outlive the model.
  explicit FlightModel(const Scenario& scenario, std::shared_ptr<const WorldModel> world = nullptr);

  const Scenario& scenario;
  std::shared_ptr<const WorldModel> world;
  double dt_s;             // 1 / sim.physics_hz
  std::int64_t max_steps;  // ceil(sim.max_time / dt_s)
  double inflation_m;      // planningInflation_m(scenario)
};

}  // namespace uavsim::sim
