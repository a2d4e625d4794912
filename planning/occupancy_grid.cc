#include "planning/occupancy_grid.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace uavsim::planning {

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry)
    : geometry_(geometry), cells_(static_cast<size_t>(geometry.cellCount()), 0) {}

OccupancyGrid OccupancyGrid::fromBounds(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                                        double resolution_m) {
  return OccupancyGrid(GridGeometry::fromBounds(min_W, max_W, resolution_m));
}

void OccupancyGrid::setOccupied(const Eigen::Vector3i& cell, bool occupied) {
  if (!contains(cell)) {
    std::ostringstream msg;
    msg << "cell [" << cell.transpose() << "] is outside the grid of [" << size().transpose()
        << "] cells (valid indices are 0 .. size - 1)";
    throw std::invalid_argument(msg.str());
  }
  cells_[geometry_.flatIndex(cell)] = occupied ? 1 : 0;
}

void OccupancyGrid::clear() { std::fill(cells_.begin(), cells_.end(), uint8_t{0}); }

int64_t OccupancyGrid::occupiedCount() const {
  return std::count_if(cells_.begin(), cells_.end(), [](uint8_t c) { return c != 0; });
}

}  // namespace uavsim::planning
