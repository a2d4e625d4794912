#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/clearance/clearance_monitor.h"
#include "sim/mission/world_model.h"
#include "sim/scenario/mission_keys.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// The mission's geometry against its world, after loading: start and goal must be clear of
// every obstacle inflated by safety_radius plus the vehicle radius; a land mission gets its
// approach point (Mission::approach_W), an inspect_line mission its pass (Mission::track_W,
// and goal_W its last point). Throws LoadError at the mission's keys, like the loader: `keys`
// are where the document that gave `scenario` wrote them (ScenarioDocument::missionKeys(),
// instantiate()). `geometry` must be the clearance geometry of scenario.world.
void resolveMissionGeometry(Scenario& scenario, const MissionKeys& keys,
                            const ClearanceMonitor::Geometry& geometry);
// The same, building the world's clearance geometry for the checks.
void resolveMissionGeometry(Scenario& scenario, const MissionKeys& keys);

// loadScenario() and resolveMissionGeometry(): a scenario ready to fly.
Scenario loadMission(const std::string& path, const std::vector<Override>& overrides = {},
                     const LoadOptions& options = {});

// A scenario ready to fly with the model of its world, whose clearance geometry resolved the
// mission: what one process builds of a world once (planning, the flight and its stages read
// the same model).
struct CompiledMission {
  Scenario scenario;
  std::shared_ptr<const WorldModel> world;
};
CompiledMission compileMission(const std::string& path, const std::vector<Override>& overrides = {},
                               const LoadOptions& options = {});
// The same for a scenario already loaded, with where its mission's keys were written.
CompiledMission compileMission(Scenario scenario, const MissionKeys& keys);

}  // namespace uavsim::sim
