#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// The grid a planner may not enter for an occupancy that changes in flight, kept up to date
// incrementally: the same cells as DistanceField(occupancy).inflate(radius_m) together with
// `always_blocked` (e.g. the band above the ground), but a cell that becomes occupied only
// stamps the ball of cells around it, and one that becomes free only looks again at the cells
// of its ball; an update that frees so many cells that this would cost more than the whole grid
// recomputes it.
class InflatedMap {
 public:
  // Throws std::invalid_argument for grids of different geometry or a radius that is negative
  // or not finite.
  InflatedMap(const OccupancyGrid& occupancy, double radius_m, OccupancyGrid always_blocked);

  // Brings the blocked grid to `occupancy` (same geometry). Returns the cells that became
  // occupied (empty also when something was only freed).
  const std::vector<Eigen::Vector3i>& update(const OccupancyGrid& occupancy);

  const OccupancyGrid& blocked() const { return blocked_; }
  const OccupancyGrid& occupancy() const { return occupancy_; }
  double radius_m() const { return radius_m_; }
  // Full recomputations so far (the first one included).
  std::int64_t rebuilds() const { return rebuilds_; }

 private:
  void rebuild();
  void stamp(const Eigen::Vector3i& cell);

  double radius_m_;
  OccupancyGrid occupancy_;
  OccupancyGrid always_blocked_;
  OccupancyGrid blocked_;
  std::vector<Eigen::Vector3i> ball_;  // offsets of the cells a newly occupied cell blocks
  std::vector<Eigen::Vector3i> added_;
  std::vector<Eigen::Vector3i> freed_;
  std::int64_t rebuilds_ = 0;
};

}  // namespace uavsim::planning
