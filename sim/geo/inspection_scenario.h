#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/model/world.h"

namespace uavsim::sim::geo {

// What `import-osm --scenario` needs besides the world it made.
struct InspectionScenarioOptions {
  std::string name;        // the scenario's name
  std::string world_path;  // the world file as the scenario names it (relative to its folder)
  std::string circuit;     // the line to inspect: line_w<WAY>
  std::string header;      // comment lines (each starting with '#') written first
  // The ground's height at a world point (a DEM); none: the world's flat ground.
  std::function<std::optional<double>(const Eigen::Vector2d&)> ground_z;
  double max_time_s = 900.0;
  double reserve_pct = 20.0;
};

struct InspectionScenario {
  std::string yaml;
  std::string from_tower, to_tower;
  std::vector<Eigen::Vector3d> takeoff_points_W;
};

// An inspect_line scenario of the whole circuit (docs/osm.md, "The inspection scenario"): from
// its first tower (the way's order) to its last, the pass on the left of the direction of flight,
// and a take-off point beside every tower: the nearest point kTakeoffOffsets_m across the line
// from it (left first, then right) that lies kTakeoffClear_m clear, horizontally, of every object
// but the terrain and of every conductor, and inside the bounds; kTakeoffHeight_m above the
// ground. A tower with no such point has none. Throws LoadError (at the world's file) when the
// circuit is not one chain or no tower has a take-off point.
InspectionScenario inspectionScenario(const World& world, const InspectionScenarioOptions& options);

inline constexpr double kTakeoffClear_m = 5.0;   // chosen, not measured
inline constexpr double kTakeoffHeight_m = 3.0;  // chosen
inline constexpr double kTakeoffMinOffset_m = 30.0, kTakeoffMaxOffset_m = 150.0,
                        kTakeoffOffsetStep_m = 10.0;  // chosen

}  // namespace uavsim::sim::geo
