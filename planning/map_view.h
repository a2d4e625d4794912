#pragma once

#include <cstdint>

#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// A map that changes while the vehicle flies, as a planner sees it: occupancy on a fixed grid
// (the mission's planning grid: same bounds and resolution, not inflated), what is known a priori
// plus what has been sensed since. Re-planning watches revision() to learn that something changed
// and re-plans on occupancy().
class MapView {
 public:
  virtual ~MapView() = default;
  virtual const OccupancyGrid& occupancy() const = 0;
  // Bumped every time any cell of occupancy() changes state; starts at 0.
  virtual std::uint64_t revision() const = 0;
};

}  // namespace uavsim::planning
