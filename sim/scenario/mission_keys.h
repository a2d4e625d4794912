#pragma once

#include <vector>

#include "sim/scenario/key_location.h"

namespace uavsim::sim {

// Where the mission's keys were written, for the checks of its geometry against the world
// (sim/mission/mission_geometry.h), which come after loading. They belong to the document and
// its --set values (ScenarioDocument), not to the scenario flown.
struct MissionKeys {
  KeyLocation start;
  KeyLocation goal;
  KeyLocation line;
  KeyLocation tower;            // inspect_tower
  KeyLocation standoff;         // inspect_line, inspect_tower
  bool standoff_given = false;  // inspect_tower derives one from the camera without it
  KeyLocation circuit;          // or, without one, from_tower: where a stretch's errors go
  KeyLocation pad;
  KeyLocation approach_height;
  bool approach_height_given = false;
  std::vector<KeyLocation> waypoints;  // each waypoint's `p`
};

}  // namespace uavsim::sim
