#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"

namespace uavsim::planning {

// A dense 3D occupancy grid: one byte per cell (0 free, 1 occupied) in flat storage, x
// fastest (see GridGeometry). Everything outside the grid counts as occupied for the
// planners.
class OccupancyGrid {
 public:
  // All cells free.
  explicit OccupancyGrid(const GridGeometry& geometry);
  // The grid covering [min_W, max_W] at resolution_m (GridGeometry::fromBounds), all free.
  static OccupancyGrid fromBounds(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                                  double resolution_m);

  const GridGeometry& geometry() const { return geometry_; }
  const Eigen::Vector3i& size() const { return geometry_.size(); }
  double resolution_m() const { return geometry_.resolution_m(); }
  int64_t cellCount() const { return geometry_.cellCount(); }
  bool contains(const Eigen::Vector3i& cell) const { return geometry_.contains(cell); }

  // The cell must be inside the grid (asserted): use isBlocked() for a checked query.
  bool occupied(const Eigen::Vector3i& cell) const {
    return cells_[geometry_.flatIndex(cell)] != 0;
  }
  bool occupiedAt(int64_t flat_index) const { return cells_[flat_index] != 0; }
  // Occupied or outside the grid: what a planner must not enter.
  bool isBlocked(const Eigen::Vector3i& cell) const { return !contains(cell) || occupied(cell); }

  // Throws std::invalid_argument for a cell outside the grid.
  void setOccupied(const Eigen::Vector3i& cell, bool occupied = true);
  void setOccupiedAt(int64_t flat_index, bool occupied = true) {
    cells_[flat_index] = occupied ? 1 : 0;
  }
  void clear();

  int64_t occupiedCount() const;
  // Raw flat storage, one byte per cell, 0 or 1.
  const std::vector<uint8_t>& data() const { return cells_; }

 private:
  GridGeometry geometry_;
  std::vector<uint8_t> cells_;
};

}  // namespace uavsim::planning
