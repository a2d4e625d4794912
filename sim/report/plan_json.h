#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "sim/mission_planner.h"

namespace uavsim::sim {

// plan.json (SCENARIO_FORMAT.md) of a mission's plan; `seed` is the run's sim.seed.
nlohmann::ordered_json planJson(const MissionPlan& plan, std::uint64_t seed);

}  // namespace uavsim::sim
