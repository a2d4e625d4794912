#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "sim/mission/mission_planner.h"

namespace uavsim::sim {

// plan.json (SCENARIO_FORMAT.md) of a mission's plan; `seed` is the run's sim.seed.
nlohmann::ordered_json planJson(const MissionPlan& plan, std::uint64_t seed);

// plan.json's keys of an inspect_line stretch (docs/osm.md, "Sorties"), added to `j`: `sortie`
// (the one planned, 1-based), `sortie_model` (speed, power, endurance, reserve) and `sorties`
// (each: take-off point, towers and spans covered, length, estimated time and energy, reserve
// left) and, for the one planned, the same of the planned path (`planned`: its length, the
// reference's duration and settle_time, energy and reserve at the sortie model's power). Nothing
// for another mission.
void addSorties(nlohmann::ordered_json& j, const Scenario& scenario, const MissionPlan& plan);

}  // namespace uavsim::sim
