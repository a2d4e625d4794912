#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// The exact distance from any cell of a grid to its nearest occupied cell, answered per query:
// a KD-tree (nanoflann, exact search) over the occupied cells that border free space. Those are
// the only candidates: the nearest occupied cell to a free cell always has a free face neighbour
// (the cell one step back towards the query is nearer, so free). Costs the occupied cells to
// list and the border to index, not the grid's volume. Answers are remembered in a small
// direct-mapped table (a planner's queries come in runs along a path, the eight corners of one
// interpolation shared by the next); its entries are single atomic words, so queries may run
// from several threads.
class NearestOccupied {
 public:
  explicit NearestOccupied(const OccupancyGrid& grid);
  ~NearestOccupied();
  NearestOccupied(const NearestOccupied&) = delete;
  NearestOccupied& operator=(const NearestOccupied&) = delete;

  const OccupancyGrid& occupancy() const { return occupancy_; }
  // The occupied cells with a free face neighbour inside the grid, in flat-index order.
  const std::vector<Eigen::Vector3i>& border() const { return border_; }

  // Squared distance in cell units (an exact integer) from a cell inside the grid to the nearest
  // occupied cell, between centres: 0 on an occupied cell, +infinity when none is occupied.
  double squaredDistance_cells(const Eigen::Vector3i& cell) const;

 private:
  struct Index;
  static constexpr int kMemoBits = 12;

  double search(const Eigen::Vector3i& cell) const;

  OccupancyGrid occupancy_;
  std::vector<Eigen::Vector3i> border_;
  std::unique_ptr<Index> index_;
  // Bit 63 set: bits 0-30 a flat index, bits 31-62 its squared distance.
  mutable std::array<std::atomic<uint64_t>, size_t{1} << kMemoBits> memo_{};
};

}  // namespace uavsim::planning
